#pragma once
// Seeded views of a ChArUco board as a person takes them to calibrate a camera: the board large
// in the image, tilted, over all of the image, and in many views partly out of it (a board
// reaching past the image edge is how the image corners get covered). The camera is the one to
// be calibrated, with its distortion, so the views have known intrinsics. The generator that the
// calibration tests and the ChArUco bench share.

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include <waymark/boards/charuco_print.h>
#include <waymark/core/camera.h>
#include <waymark/core/rigid3.h>
#include <waymark/sim/renderer.h>

namespace waymark {

struct CharucoCalibrationViewSpec {
  Camera camera;  // the camera that takes the views, distortion included
  // The board. Its marker and square must print on whole pixels at kCharucoPrintPxPerCell
  // (e.g. a marker 0.75 or 0.5 of the square for 6x6 families), so the chessboard corners lie
  // exactly where charuco_corners_in_board() puts them; validate() checks it.
  CharucoBoardSpec board;
  // Width of the board's squares as seen face-on, as a fraction of the image width. A board
  // wider than the image can only be seen in part. Default 0.6..1.3.
  double min_width_fraction = 0.6;
  double max_width_fraction = 1.3;
  // Angle between the board's normal and the line of sight, degrees, in [0, 70]. Default 20..50:
  // the perspective that pins the focal length down.
  double min_tilt_deg = 20;
  double max_tilt_deg = 50;
  // Chance that a view is partial: between min_visible_fraction and all but one of the
  // chessboard corners in the image. The others show every corner. Default 0.6, 0.3.
  double partial_chance = 0.6;
  double min_visible_fraction = 0.3;
  // Mild imaging: Gaussian blur and sensor noise. Default 0.6 px, 2 grey levels.
  double blur_sigma_px = 0.6;
  double noise_sigma_grey = 2.0;

  // Throws InvalidArgument naming the first bad field.
  void validate() const;
};

struct CharucoCalibrationView {
  RenderedImage rendered;  // truth[0] is the board ("charuco")
  Rigid3 camera_from_board;
  // Each chessboard corner's true position, by OpenCV's corner id (Camera::project of the
  // corner), or nullopt when it is not at least 3 px inside the image.
  std::vector<std::optional<Eigen::Vector2d>> corners_px;
  int corners_in_image = 0;
  bool partial = false;
};

// The view drawn from `seed`; views from nearby seeds are independent. Throws InvalidArgument for
// a bad spec or when no pose of the wanted kind is found.
CharucoCalibrationView random_charuco_calibration_view(const CharucoCalibrationViewSpec& spec,
                                                       std::uint64_t seed);

}  // namespace waymark
