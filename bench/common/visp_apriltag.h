#pragma once
// ViSP's AprilTag test images (Debian visp-images-data, GPL-2, read in place from
// /usr/share/visp-images-data/ViSP-images/AprilTag/): the images, their families, tag sizes,
// cameras and true poses, converted to waymark's conventions here and nowhere else. Shared by
// bench/markers (visp_data.h: corners) and bench/pose (visp.cc: poses). The facts come from
// ViSP 3.5's tests (testAprilTag.cpp, perfApriltagDetection.cpp in libvisp-dev's HTML docs):
//
// * renders (benchmark/<W>x<H>/<stem>_<W>x<H>.png): one image per family, tags 0..4, ViSP's tag
//   size 0.25 m (0.125 m for ids 3 and 4) times the family's tagSizeScales (the border square
//   over AprilTag's total width, white ring included). The poses cMo_<id>.txt exist only under
//   640x480; the 1920x1080 renders show the same scene (the poses projected through the
//   perfApriltagDetection intrinsics land on libapriltag's 1920x1080 corners) and use them too.
// * photo AprilTag.pgm: twelve tag36h11 of 53 mm border square (= the printed square), ids 8..19.
//   ground_truth_pose.txt is no truth: it is ViSP's own estimate (vpDetectorAprilTag,
//   HOMOGRAPHY_VIRTUAL_VS, quad_decimate 1), which testAprilTag.cpp checks its result against
//   within 0.005; poses against it measure agreement with ViSP, not accuracy.

#include <fstream>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include <waymark/core/camera.h>
#include <waymark/core/rigid3.h>

namespace waymark::bench {

struct VispTag {
  int id = 0;
  double printed_side_m = 0;  // waymark's marker size (docs/ARCHITECTURE.md, "Sizes")
  // ViSP's cMo in waymark's marker frame (visp_apriltag.cc says why it is unchanged).
  Rigid3 camera_from_marker;
};

struct VispImage {
  std::string stem;    // ViSP's family stem, "tag36_11"
  std::string family;  // waymark's name (family.h), "apriltag_36h11"
  std::string source;  // "ViSP 640x480/tag36_11_640x480.png", for reports
  cv::Mat gray;        // CV_8UC1
  Camera camera;       // ViSP's intrinsics in waymark's pixels, no distortion
  std::vector<VispTag> tags;
};

// The folder, with its trailing '/'.
const std::string& visp_apriltag_dir();

// The eight renders at width x height: 640x480 or 1920x1080 (InvalidArgument otherwise), with
// the true poses. Throws IoError naming a file that is missing or malformed.
std::vector<VispImage> visp_renders(int width_px, int height_px);

// The photo AprilTag.pgm with ViSP's own poses (see above). Throws IoError as above.
VispImage visp_photo();

// An image or text file of the folder; IoError naming it (and how to install it) otherwise.
cv::Mat read_visp_gray(const std::string& path);
std::ifstream open_visp_text(const std::string& path);

// The id in a tag's message of the photo's files, "36h11_id:_<id>" (vpDetectorAprilTag's message,
// spaces as '_'); IoError naming `path` otherwise.
int visp_photo_tag_id(const std::string& path, const std::string& message);

}  // namespace waymark::bench
