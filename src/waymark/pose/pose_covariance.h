#pragma once
// The uncertainty of a pose fitted to image points, to first order: with independent Gaussian
// noise of standard deviation sigma on every pixel coordinate, the least-squares pose has
// covariance sigma^2 (J^T J)^-1, J the Jacobian of the projected points with respect to the pose
// at the fit (Hartley & Zisserman, "Multiple View Geometry", 2nd ed., section 5.2).
//
// Parameterisation of the 6 dof, in this order: a small rotation vector w (radians) in the
// camera frame, applied on the left, then a translation d (metres) in the camera frame:
//   camera_from_target(w, d) = (Exp(w) * R, t + d),   R, t the fitted rotation and translation.
// So w turns the target about its own origin, with axes those of the camera (x right, y down,
// z forward), and d moves the origin. The error of a pose estimate against the truth in these
// coordinates is pose_error(estimate, truth).

#include <vector>

#include <Eigen/Core>

#include <waymark/core/camera.h>
#include <waymark/core/rigid3.h>

namespace waymark {

using PoseCovariance = Eigen::Matrix<double, 6, 6>;
using PoseVector = Eigen::Matrix<double, 6, 1>;

// The 2N x 6 Jacobian of the N projected points (x0, y0, x1, y1, ...) with respect to (w, d),
// through the camera's distortion model (central differences of Camera::project). Throws
// InvalidArgument when a point is at or behind the camera.
Eigen::MatrixXd projection_jacobian(const Camera& camera, const Rigid3& camera_from_target,
                                    const std::vector<Eigen::Vector3d>& points_in_target);

// sigma^2 (J^T J)^-1 for corner noise `corner_sigma_px` per coordinate (> 0). Throws
// InvalidArgument when the points do not fix the pose (fewer than 3, or all on a line).
PoseCovariance pose_covariance(const Camera& camera, const Rigid3& camera_from_target,
                               const std::vector<Eigen::Vector3d>& points_in_target,
                               double corner_sigma_px);

// (w, d) that takes `estimate` to `truth`: truth = (Exp(w) * R_estimate, t_estimate + d).
PoseVector pose_error(const Rigid3& estimate, const Rigid3& truth);

// Standard deviations a person reads, from a covariance in the parameterisation above.
struct PoseSigma {
  Eigen::Vector3d translation_mm = Eigen::Vector3d::Zero();  // along the camera's x, y, z
  double along_ray_mm = 0;  // along the line of sight to the target's origin
  // About the camera's x, y, z axes through the target's origin.
  Eigen::Vector3d rotation_deg = Eigen::Vector3d::Zero();
};
PoseSigma pose_sigma(const PoseCovariance& covariance, const Rigid3& camera_from_target);

}  // namespace waymark
