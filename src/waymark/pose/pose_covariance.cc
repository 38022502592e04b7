#include <waymark/pose/pose_covariance.h>

#include <cmath>
#include <numbers>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>

#include <waymark/core/error.h>

namespace waymark {
namespace {

// Step of the central differences: the projection is smooth over far larger steps, and 1e-6 rad
// or m keeps the rounding error (about 1e-16 * 1e4 px / 1e-6) far below any corner noise.
constexpr double kStep = 1e-6;

Eigen::Quaterniond exp_rotation(const Eigen::Vector3d& w) {
  const double angle = w.norm();
  if (angle < 1e-300) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, w / angle));
}

Rigid3 perturbed(const Rigid3& pose, const PoseVector& delta) {
  return Rigid3(exp_rotation(delta.head<3>()) * pose.rotation(),
                pose.translation_m() + delta.tail<3>());
}

Eigen::Vector2d project_or_throw(const Camera& camera, const Eigen::Vector3d& point_in_camera) {
  const auto px = camera.project(point_in_camera);
  if (!px) throw InvalidArgument("pose covariance: a target point is at or behind the camera");
  return *px;
}

}  // namespace

Eigen::MatrixXd projection_jacobian(const Camera& camera, const Rigid3& camera_from_target,
                                    const std::vector<Eigen::Vector3d>& points_in_target) {
  const auto n = static_cast<Eigen::Index>(points_in_target.size());
  Eigen::MatrixXd jacobian(2 * n, 6);
  for (int k = 0; k < 6; ++k) {
    PoseVector delta = PoseVector::Zero();
    delta[k] = kStep;
    const Rigid3 plus = perturbed(camera_from_target, delta);
    const Rigid3 minus = perturbed(camera_from_target, -delta);
    for (Eigen::Index i = 0; i < n; ++i) {
      const Eigen::Vector3d& p = points_in_target[static_cast<std::size_t>(i)];
      jacobian.block<2, 1>(2 * i, k) =
          (project_or_throw(camera, plus * p) - project_or_throw(camera, minus * p)) / (2 * kStep);
    }
  }
  return jacobian;
}

PoseCovariance pose_covariance(const Camera& camera, const Rigid3& camera_from_target,
                               const std::vector<Eigen::Vector3d>& points_in_target,
                               double corner_sigma_px) {
  if (!(corner_sigma_px > 0) || !std::isfinite(corner_sigma_px)) {
    throw InvalidArgument("pose covariance: corner sigma " + std::to_string(corner_sigma_px) +
                          " px must be positive");
  }
  const Eigen::MatrixXd jacobian =
      projection_jacobian(camera, camera_from_target, points_in_target);
  const PoseCovariance information = jacobian.transpose() * jacobian;
  const Eigen::LDLT<PoseCovariance> ldlt(information);
  // The smallest pivot against the largest: 1e-12 is where the points stop fixing some direction
  // of the pose (collinear points leave the rotation about their line free).
  const Eigen::VectorXd pivots = ldlt.vectorD();
  if (ldlt.info() != Eigen::Success || !(pivots.minCoeff() > 1e-12 * pivots.maxCoeff())) {
    throw InvalidArgument(
        "pose covariance: the points do not fix the pose (fewer than 3, or all on a line)");
  }
  return corner_sigma_px * corner_sigma_px * ldlt.solve(PoseCovariance::Identity());
}

PoseVector pose_error(const Rigid3& estimate, const Rigid3& truth) {
  const Eigen::AngleAxisd turn(truth.rotation() * estimate.rotation().inverse());
  PoseVector error;
  error.head<3>() = turn.angle() * turn.axis();
  error.tail<3>() = truth.translation_m() - estimate.translation_m();
  return error;
}

PoseSigma pose_sigma(const PoseCovariance& covariance, const Rigid3& camera_from_target) {
  PoseSigma sigma;
  const Eigen::Vector3d ray = camera_from_target.translation_m().normalized();
  sigma.translation_mm = 1e3 * covariance.diagonal().tail<3>().cwiseSqrt();
  sigma.along_ray_mm = 1e3 * std::sqrt(ray.dot(covariance.bottomRightCorner<3, 3>() * ray));
  sigma.rotation_deg = (180 / std::numbers::pi) * covariance.diagonal().head<3>().cwiseSqrt();
  return sigma;
}

}  // namespace waymark
