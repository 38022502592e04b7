#include <waymark/pose/planar_pose.h>

#include <algorithm>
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
    double rms = 0;
    bool refined = false;
  };
  const auto candidate = [&](int i) {
    const Rigid3 pose = to_rigid3(rvecs[i], tvecs[i]);
    return Candidate{pose, reprojection_rms_px(camera, pose, points_in_target, points_px)};
  };
  std::vector<Candidate> closed_form;
  for (int i = 0; i < count; ++i) closed_form.push_back(candidate(i));
  std::vector<Candidate> candidates = closed_form;
  if (options.refine) {
    for (int i = 0; i < count; ++i) {
      cv::solvePnPRefineLM(object, image, k, d, rvecs[i], tvecs[i]);
      candidates[i] = candidate(i);
      candidates[i].refined = true;
    }
  }
  const auto by_rms = [](const Candidate& a, const Candidate& b) { return a.rms < b.rms; };
  std::sort(candidates.begin(), candidates.end(), by_rms);
  if (count == 2 && options.refine &&
      rotation_angle_between_rad(candidates[0].pose, candidates[1].pose) <
          PlanarPose::kCollapseAngleRad) {
    // Both refinements ended in the same minimum: the worse closed-form start is the best
    // estimate of the other pose there is.
    candidates[1] = *std::max_element(closed_form.begin(), closed_form.end(), by_rms);
  }
  const Candidate& alternative = candidates.back();
  PlanarPose result;
  result.camera_from_target = candidates[0].pose;
  result.reprojection_rms_px = candidates[0].rms;
  result.alternative_camera_from_target = alternative.pose;
  result.alternative_reprojection_rms_px = alternative.rms;
  result.alternative_refined = alternative.refined;
  return result;
}

}  // namespace waymark
