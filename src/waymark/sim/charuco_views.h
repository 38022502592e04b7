#pragma once
// Seeded random views of a printed ChArUco board (boards/charuco_print.h) as phones photograph
// them, with exact ground truth for every marker: the generator that tests and the marker
// benchmark share for boards whose markers are small (about 3 px per cell) and sit close to the
// black squares. A view shows the whole board (its white paper margin may be cut) facing the
// camera, tilted by [min_tilt_deg, max_tilt_deg] about a random in-plane axis, turned by any
// angle in its plane, anywhere in the image, at a distance where every marker's printed square
// is [min_side_px, max_side_px] long as seen. Each view draws the marker side as a fraction of
// the square from [min_marker_fraction, max_marker_fraction]. The camera is an ideal pinhole.
//
// Conditions::kPhone is what phone photos of a sheet on a desk carry: sharp but aliased edges
// of a photo shrunk without a low-pass filter or soft focus, sensor noise, the phone's
// sharpening halos and JPEG, uneven light, paper greyer than white and ink lighter than black,
// and on some views a shadow edge across the board.

#include <cstdint>
#include <vector>

#include <opencv2/core/mat.hpp>

#include <waymark/boards/charuco_print.h>
#include <waymark/sim/marker_views.h>
#include <waymark/sim/renderer.h>

namespace waymark {

struct CharucoViewSpec {
  // Image size (px) and the ideal pinhole's horizontal field of view (degrees, < 170).
  int width_px = 640;
  int height_px = 480;
  double horizontal_fov_deg = 60.0;
  // Squares, square side and family; board.marker_m is replaced in every view by
  // square_m times a fraction drawn from [min_marker_fraction, max_marker_fraction].
  CharucoBoardSpec board;
  double min_marker_fraction = 0.7;
  double max_marker_fraction = 0.8;
  // White paper around the squares, in squares (the sheet the board is printed on).
  double margin_squares = 0.5;
  // The longest side of every marker's printed square as seen, px. Default 18..30 (about 3 px
  // per cell of a 6x6 marker, as in OpenCV's ChArUco tutorial photos).
  double min_side_px = 18;
  double max_side_px = 30;
  // Angle between the board's normal and the line of sight, degrees, in [0, 80].
  double min_tilt_deg = 0;
  double max_tilt_deg = 50;
  enum class Conditions {
    kClean,  // ideal light, no blur, noise, sharpening or compression
    // Half the views shrunk from a finer image by nearest neighbour (downscale_factor 5,
    // blur 0..0.2 px: sharp single-step edges, stair-stepped and aliased, as OpenCV's tutorial
    // photos are), the other half in soft focus (Gaussian blur 0.6..1.4 px); then noise 1..3
    // grey levels, sharpening (amount 0.3..1.2, radius 0.8..1.6 px) on 90 % of views, JPEG
    // 70..95, gain 0.75..1.1, offset -10..15, gradient up to 30 %, contrast 0.6..0.95, and on
    // 30 % of views a straight shadow edge across the board keeping 55..85 % of the light.
    kPhone,
  };
  Conditions conditions = Conditions::kPhone;
  MarkerViewSpec::BackgroundKind background = MarkerViewSpec::BackgroundKind::kMixed;
  std::vector<cv::Mat> background_photos;  // CV_8UC1 photos, any size; needed by kPhoto

  // Throws InvalidArgument naming the first bad field.
  void validate() const;
};

struct CharucoView {
  // rendered.truth[0] is the board (target "charuco"), keypoints every marker's corners.
  RenderedImage rendered;
  // Every marker of the board, in id order: family, id, corners TL, TR, BR, BL as printed, its
  // longest side and the board's tilt.
  std::vector<MarkerTruth> markers;
  double marker_fraction = 0;  // marker side / square side of this view's board
};

// The view drawn from `seed`; views from nearby seeds are independent. Throws InvalidArgument
// for a bad spec or when no pose fits the board in the image with its markers in the side range.
CharucoView random_charuco_view(const CharucoViewSpec& spec, std::uint64_t seed);

}  // namespace waymark
