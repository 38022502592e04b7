#pragma once
// One view of a calibration target: the target's points the detector found in an image, each
// with where it lies on the target. A checkerboard view holds every inner corner; a ChArUco
// view holds the corners that were visible, so a board partly out of view still counts.

#include <string>
#include <vector>

#include <Eigen/Core>

namespace waymark {

struct CalibrationView {
  std::string source;  // where the view came from (image path, "video.mp4#17"), for reports
  // The points found, pixels.
  std::vector<Eigen::Vector2d> corners_px;
  // The same points on the target, board frame (z = 0), metres; one per corners_px, in the
  // same order. A checkerboard's are Checkerboard::corners_in_board(), in that order.
  std::vector<Eigen::Vector3d> corners_in_board_m;
  // Blur of the view's edges as a Gaussian standard deviation, px (calib/sharpness.h), or
  // negative when not measured. Only the advice uses it.
  double blur_px = -1;
};

// Fewest points a view of a partly visible board must hold to be used. Each view brings six
// unknowns of its own (the board's pose), so its points must first pay for those: four points
// fix a homography and a pose exactly and leave nothing over to check them, and a view with
// five or fewer contributes a per-view RMS that says little and lets one bad corner bend its
// pose unseen by the outlier rejection. Six points (12 equations) leave six for the
// intrinsics and for the RMS that outlier rejection reads.
inline constexpr int kMinCalibrationViewPoints = 6;

// True when the points (board frame, z = 0) hold at least kMinCalibrationViewPoints and do not
// all lie on one line: points on a line (one row of a board) fix no homography, and the fit's
// initial guess from the view (Zhang's closed form) breaks down.
bool has_enough_calibration_points(const std::vector<Eigen::Vector3d>& corners_in_board_m);

}  // namespace waymark
