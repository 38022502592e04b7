#include <waymark/pose/planar_pose.h>

#include <cmath>
#include <limits>
#include <string>

#include <opencv2/calib3d.hpp>

#include <waymark/core/error.h>

namespace waymark {
namespace {

Rigid3 to_rigid3(const cv::Mat& rvec, const cv::Mat& tvec) {
  return Rigid3::from_rvec_tvec({rvec.at<double>(0), rvec.at<double>(1), rvec.at<double>(2)},
                                {tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2)});
}

void check_input(const std::vector<Eigen::Vector3d>& points_in_target,
                 const std::vector<Eigen::Vector2d>& points_px) {
  if (points_in_target.size() != points_px.size()) {
    throw InvalidArgument("planar pose: " + std::to_string(points_in_target.size()) +
                          " target points but " + std::to_string(points_px.size()) + " pixels");
  }
  if (points_in_target.size() < 4) {
    throw InvalidArgument("planar pose needs at least 4 points, got " +
                          std::to_string(points_in_target.size()));
  }
  for (const auto& p : points_in_target) {
    if (std::abs(p.z()) > 1e-9) {
      throw InvalidArgument("planar pose: target points must lie on the plane z = 0");
    }
  }
}

}  // namespace

double PlanarPose::ambiguity_ratio() const {
  if (alternative_reprojection_rms_px <= 0) return 1.0;
  return reprojection_rms_px / alternative_reprojection_rms_px;
}

double reprojection_rms_px(const Camera& camera, const Rigid3& camera_from_target,
                           const std::vector<Eigen::Vector3d>& points_in_target,
                           const std::vector<Eigen::Vector2d>& points_px) {
  double sum_sq = 0;
  for (std::size_t i = 0; i < points_in_target.size(); ++i) {
    const auto projected = camera.project(camera_from_target * points_in_target[i]);
    if (!projected) return std::numeric_limits<double>::infinity();
    sum_sq += (*projected - points_px[i]).squaredNorm();
  }
  return std::sqrt(sum_sq / static_cast<double>(points_in_target.size()));
}

PlanarPose solve_planar_pose(const Camera& camera,
                             const std::vector<Eigen::Vector3d>& points_in_target,
                             const std::vector<Eigen::Vector2d>& points_px,
                             const PlanarPoseOptions& options) {
  check_input(points_in_target, points_px);
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> image;
  object.reserve(points_in_target.size());
  image.reserve(points_px.size());
  for (const auto& p : points_in_target) object.emplace_back(p.x(), p.y(), 0.0);
  for (const auto& p : points_px) image.emplace_back(p.x(), p.y());

  const cv::Mat k = camera.camera_matrix();
  const cv::Mat d = camera.distortion_coefficients();
  std::vector<cv::Mat> rvecs;
  std::vector<cv::Mat> tvecs;
  const int count =
      cv::solvePnPGeneric(object, image, k, d, rvecs, tvecs, false, cv::SOLVEPNP_IPPE);
  if (count == 0) {
    throw InvalidArgument("planar pose: the points are degenerate (collinear or repeated)");
  }
  struct Candidate {
    Rigid3 pose;
    double rms;
  };
  std::vector<Candidate> candidates;
  for (int i = 0; i < count; ++i) {
    const Rigid3 pose = to_rigid3(rvecs[i], tvecs[i]);
    candidates.push_back({pose, reprojection_rms_px(camera, pose, points_in_target, points_px)});
  }
  if (candidates.size() == 2 && candidates[1].rms < candidates[0].rms) {
    std::swap(candidates[0], candidates[1]);
    std::swap(rvecs[0], rvecs[1]);
    std::swap(tvecs[0], tvecs[1]);
  }
  // Only the winner is refined: started from the other closed-form solution, the refinement
  // often slides into the winner's basin and would hide the ambiguity it is meant to show.
  if (options.refine) {
    cv::solvePnPRefineLM(object, image, k, d, rvecs[0], tvecs[0]);
    const Rigid3 pose = to_rigid3(rvecs[0], tvecs[0]);
    candidates[0] = {pose, reprojection_rms_px(camera, pose, points_in_target, points_px)};
  }
  PlanarPose result;
  result.camera_from_target = candidates[0].pose;
  result.reprojection_rms_px = candidates[0].rms;
  result.alternative_camera_from_target = candidates.back().pose;
  result.alternative_reprojection_rms_px = candidates.back().rms;
  return result;
}

}  // namespace waymark
