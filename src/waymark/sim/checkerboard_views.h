#pragma once
// Seeded random views of a checkerboard with exact ground truth: the one synthetic-scene
// generator that tests and benchmarks share, so accuracy is measured on the same kind of
// problem everywhere. A view places the board at a log-uniform distance (near and far equally
// represented), tilted about a random axis in its plane, turned by any angle in its plane and
// anywhere in the image with its whole checkered area in view (the white margin may be cut,
// as when a board fills the view); the camera is an ideal pinhole with the given field of view.

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include <waymark/boards/checkerboard.h>
#include <waymark/sim/renderer.h>
#include <waymark/sim/scene.h>

namespace waymark {

struct CheckerboardViewSpec {
  CheckerboardGrid grid{9, 6};
  double square_m = 0.025;
  int width_px = 640;
  int height_px = 480;
  double horizontal_fov_deg = 70.0;
  double min_distance_m = 0.3;
  double max_distance_m = 3.0;
  double max_tilt_deg = 60.0;
  enum class Conditions {
    // Uniform grey background, ideal light, no blur or compression; noise_sigma_grey of noise.
    kClean,
    // What cameras meet: random gain, offset, gradient, low contrast, sometimes a specular hot
    // spot (up to 160 grey levels: brighter erases the corners themselves), Gaussian or motion
    // blur, noise up to 6 grey levels, JPEG; background procedural clutter (50 %), one of
    // background_photos (30 %) or uniform grey (20 %).
    kVaried,
  };
  Conditions conditions = Conditions::kVaried;
  double noise_sigma_grey = 0.0;           // kClean only, grey levels
  std::vector<cv::Mat> background_photos;  // kVaried only: CV_8UC1 photos, any size

  // Throws InvalidArgument naming the first bad field.
  void validate() const;
};

struct CheckerboardView {
  RenderedImage rendered;  // rendered.truth[0] is the board, keypoints = inner corners
  double distance_m = 0;   // from the camera centre to the board's centre along the optical axis
  double tilt_deg = 0;     // angle between the board's normal and the line of sight
  // The narrowest square in the image: min_square_width_px of the truth. A square seen at a
  // slant is a thin parallelogram whose width, not its side, limits what a detector can see.
  double min_square_px = 0;
};

// The view drawn from `seed`; views from nearby seeds are independent.
CheckerboardView random_checkerboard_view(const CheckerboardViewSpec& spec, std::uint64_t seed);

// `count` views; view i is random_checkerboard_view(spec, seed + i).
std::vector<CheckerboardView> random_checkerboard_views(const CheckerboardViewSpec& spec, int count,
                                                        std::uint64_t seed);

// A frame without a board under the same conditions (kVaried: procedural clutter).
cv::Mat random_empty_view(const CheckerboardViewSpec& spec, std::uint64_t seed);

// The smallest width of a square between inner corners in the image, pixels: for each square,
// the distance between each pair of opposite sides (area / their mean length), the least over
// all squares and both pairs. It is the side for a square seen face-on.
double min_square_width_px(const CheckerboardGrid& grid,
                           const std::vector<Eigen::Vector2d>& corners);

}  // namespace waymark
