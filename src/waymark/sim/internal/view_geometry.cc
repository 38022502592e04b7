#include <waymark/sim/internal/view_geometry.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <waymark/core/units.h>

namespace waymark::sim_internal {

Eigen::Quaterniond facing_rotation(const Eigen::Vector3d& ray, double spin_rad, double tilt_rad,
                                   double axis_rad) {
  const Eigen::Quaterniond to_ray =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), ray.normalized());
  const Eigen::Quaterniond facing =
      to_ray * Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX());
  const Eigen::Vector3d tilt_axis(std::cos(axis_rad), std::sin(axis_rad), 0);
  return facing * Eigen::AngleAxisd(tilt_rad, tilt_axis) *
         Eigen::AngleAxisd(spin_rad, Eigen::Vector3d::UnitZ());
}

double seen_tilt_deg(const Rigid3& camera_from_target) {
  const Eigen::Vector3d normal = camera_from_target.rotation() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d to_camera = -camera_from_target.translation_m().normalized();
  return rad_to_deg(std::acos(std::clamp(normal.dot(to_camera), -1.0, 1.0)));
}

}  // namespace waymark::sim_internal
