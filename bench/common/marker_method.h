#pragma once
// A marker detector under test, wrapped so the harnesses (bench/markers, bench/pose) treat
// waymark and every peer alike: one grayscale frame in, every marker found out, with its corners
// in waymark's convention.

#include <array>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

namespace waymark::bench {

using Quad = std::array<Eigen::Vector2d, 4>;

// One marker found: its family (family.h name), id and the printed square's corners TL, TR, BR,
// BL as printed, in pixels with (0,0) the centre of the top-left pixel. Each peer's wrapper
// converts its own corner order and pixel convention to this one.
struct Detection {
  std::string family;
  int id = 0;
  Quad corners_px;
};
using DetectFn = std::function<std::vector<Detection>(const cv::Mat& gray)>;

struct Method {
  std::string name;      // short row name in the report, e.g. "apriltag_d2"
  std::string settings;  // the parameters used, printed in the report
  // Whether the method can read a family at all (AprilTag reads no ArUco family, OpenCV 4.6 no
  // tagStandard family). On a set with several families a method is run on those it reads and
  // scored on their markers only; a set with none of them is n/a.
  std::function<bool(const std::string& family)> reads;
  // The detector for `families` (all read by the method): what the harness times, so for peers
  // one pass per family, summed, and for waymark one pass for all.
  std::function<DetectFn(const std::vector<std::string>& families)> for_families;
};

// waymark::MarkerDetector with every family of the set in one detector, default options except
// `decimation` (its speed/range knob, MarkerDetectorOptions::decimation). Named "waymark" at
// the default decimation, "waymark_d<N>" otherwise.
Method waymark_method(int decimation);
// libapriltag 3.3 with nthreads 1, the given quad_decimate (2 is its default), refine_edges and
// decode_sharpening at their defaults, 2 corrected bits (apriltag_detector_add_family's; 1 for
// the families of over 40 000 codes, see apriltag_method.cc). Reads apriltag_16h5/25h9/36h10/
// 36h11/41h12/52h13/circle21h7/circle49h12/custom48h12.
Method apriltag_method(double quad_decimate);
// libapriltag's corners p[0..3] (its pixel convention, centres at +0.5, and its order, the tag's
// BL, BR, TR, TL as printed; ViSP's files keep both) as the border square's TL, TR, BR, BL in
// waymark's pixels.
Quad border_from_apriltag_corners(const std::array<Eigen::Vector2d, 4>& p);
// cv::aruco::detectMarkers with DetectorParameters::create() (defaults), and with
// cornerRefinementMethod = CORNER_REFINE_SUBPIX when `subpix`. Reads the ArUco families of
// OpenCV 4.6 and apriltag_16h5/25h9/36h10/36h11.
Method opencv_method(bool subpix);

// The printed square of a marker of `family` whose detectable border square (family.h) is seen
// with corners `border_px` (TL, TR, BR, BL as printed): the two squares differ for reversed
// borders (apriltag_41h12: the border square is the central 5/9), and are equal otherwise.
Quad printed_square_from_border(const std::string& family, const Quad& border_px);

}  // namespace waymark::bench
