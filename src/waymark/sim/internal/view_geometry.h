#pragma once
// Geometry that the seeded view generators (marker_views, charuco_views, marker_object_views)
// share: how a plane is turned to face the camera, and the angle at which it is seen.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <waymark/core/rigid3.h>

namespace waymark::sim_internal {

// A target frame facing the camera along the line of sight `ray` (its z toward the camera, its
// y up in the image), turned in its plane by `spin` and tilted by `tilt` about an in-plane axis
// at angle `axis`, so the angle between its normal and the line of sight is `tilt` wherever it
// is in the image.
Eigen::Quaterniond facing_rotation(const Eigen::Vector3d& ray, double spin_rad, double tilt_rad,
                                   double axis_rad);

// The angle between the target's normal (its z) and the line from its origin to the camera,
// degrees: 0 face-on, 90 edge-on, beyond 90 seen from behind.
double seen_tilt_deg(const Rigid3& camera_from_target);

}  // namespace waymark::sim_internal
