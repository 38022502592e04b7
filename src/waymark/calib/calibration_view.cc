#include <waymark/calib/calibration_view.h>

#include <Eigen/Eigenvalues>

namespace waymark {

bool has_enough_calibration_points(const std::vector<Eigen::Vector3d>& corners_in_board_m) {
  const int n = static_cast<int>(corners_in_board_m.size());
  if (n < kMinCalibrationViewPoints) return false;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Eigen::Vector3d& p : corners_in_board_m) mean += p.head<2>();
  mean /= n;
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector3d& p : corners_in_board_m) {
    const Eigen::Vector2d d = p.head<2>() - mean;
    scatter += d * d.transpose();
  }
  // The spread across the points' main line against the spread along it: board points on one
  // line give 0 up to rounding; two rows of a board give far more than this bound.
  const Eigen::Vector2d spread =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(scatter).eigenvalues();
  return spread(0) > 1e-6 * spread(1);
}

}  // namespace waymark
