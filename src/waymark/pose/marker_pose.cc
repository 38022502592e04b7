#include <waymark/pose/marker_pose.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <waymark/core/error.h>
#include <waymark/markers/marker_geometry.h>
#include <waymark/pose/planar_pose.h>

namespace waymark {
namespace {

// Four corners, two coordinates each, six pose parameters.
constexpr double kResidualDof = 8 - 6;

double sum_sq_px2(double rms_px) { return 4 * rms_px * rms_px; }

}  // namespace

void MarkerPoseOptions::validate() const {
  if (!(corner_sigma_px > 0) || !std::isfinite(corner_sigma_px)) {
    throw InvalidArgument("MarkerPoseOptions::corner_sigma_px must be positive pixels (got " +
                          std::to_string(corner_sigma_px) + ")");
  }
  if (!(ambiguity_min_chi2 >= 0) || !std::isfinite(ambiguity_min_chi2)) {
    throw InvalidArgument("MarkerPoseOptions::ambiguity_min_chi2 must be 0 or more (got " +
                          std::to_string(ambiguity_min_chi2) + ")");
  }
}

MarkerPose solve_marker_pose(const Camera& camera, const std::array<Eigen::Vector2d, 4>& corners_px,
                             double side_m, const MarkerPoseOptions& options) {
  options.validate();
  const auto corners = marker_corners_in_marker(side_m);
  const std::vector<Eigen::Vector3d> corners_in_marker(corners.begin(), corners.end());
  const PlanarPose planar =
      solve_planar_pose(camera, corners_in_marker, {corners_px.begin(), corners_px.end()});
  MarkerPose pose;
  pose.best = {planar.camera_from_target, planar.reprojection_rms_px};
  pose.alternative = {planar.alternative_camera_from_target,
                      planar.alternative_reprojection_rms_px};
  pose.alternative_refined = planar.alternative_refined;
  pose.ambiguity_ratio = planar.ambiguity_ratio();

  const double best_sum_sq = sum_sq_px2(pose.best.reprojection_rms_px);
  pose.corner_sigma_px = options.corner_sigma_px;
  if (options.sigma_from_residuals) {
    pose.corner_sigma_px = std::max(pose.corner_sigma_px, std::sqrt(best_sum_sq / kResidualDof));
  }
  const double sigma2 = pose.corner_sigma_px * pose.corner_sigma_px;
  const double chi2_gap = (sum_sq_px2(pose.alternative.reprojection_rms_px) - best_sum_sq) / sigma2;
  pose.ambiguous = chi2_gap < options.ambiguity_min_chi2;

  pose.covariance = pose_covariance(camera, pose.best.camera_from_marker, corners_in_marker,
                                    pose.corner_sigma_px);
  pose.sigma = pose_sigma(pose.covariance, pose.best.camera_from_marker);
  return pose;
}

}  // namespace waymark
