#include "pose_error.h"

#include <cmath>
#include <numbers>

namespace waymark::bench {

PoseError pose_error(const Camera& camera, const Rigid3& estimate, const Rigid3& truth) {
  PoseError e;
  const Eigen::Vector3d d = estimate.translation_m() - truth.translation_m();
  e.translation_mm = 1000 * d.norm();
  e.translation_pct = 100 * d.norm() / truth.translation_m().norm();
  e.rotation_deg = rotation_angle_between_rad(estimate, truth) * 180 / std::numbers::pi;
  const double z = truth.translation_m().z();
  e.lateral_px = Eigen::Vector2d(camera.fx_px() * d.x() / z, camera.fy_px() * d.y() / z);
  return e;
}

bool normal_is_mirrored(const Rigid3& estimate, const Rigid3& truth) {
  const Eigen::Vector3d sight = truth.translation_m().normalized();
  const Eigen::Vector3d normal = truth.rotation_matrix().col(2);
  const Eigen::Vector3d mirrored = 2 * normal.dot(sight) * sight - normal;
  const Eigen::Vector3d estimated = estimate.rotation_matrix().col(2);
  return estimated.dot(mirrored) > estimated.dot(normal);
}

}  // namespace waymark::bench
