#include <waymark/sim/internal/placed_target.h>

#include <Eigen/LU>

namespace waymark::sim_internal {

PlacedTarget::PlacedTarget(const SceneTarget& target)
    : texture_(target.print.gray.data),
      stride_(static_cast<std::ptrdiff_t>(target.print.gray.step[0])),
      cols_(target.print.gray.cols),
      rows_(target.print.gray.rows) {
  const Eigen::Matrix3d rotation = target.camera_from_target.rotation_matrix();
  const Eigen::Vector3d& t = target.camera_from_target.translation_m();
  // The face is seen when the camera centre (the origin) lies on the +z side of the plane:
  // normal . (origin - t) > 0. This also keeps the plane homography below invertible.
  front_facing_ = rotation.col(2).dot(-t) > 0;
  // A point (x, y, 0) of the target lands at camera point [r1 r2 t] (x, y, 1), whose
  // normalised image is that over its z; the inverse takes normalised points back to
  // (x, y, 1) / z.
  Eigen::Matrix3d camera_from_plane;
  camera_from_plane << rotation.col(0), rotation.col(1), t;
  const TargetPrint& print = target.print;
  const double s = print.metres_per_pixel;
  const Eigen::Vector2d& top_left = print.top_left_in_target_m;
  Eigen::Matrix3d print_from_plane;
  print_from_plane << 1 / s, 0, -top_left.x() / s,  //
      0, -1 / s, top_left.y() / s,                  //
      0, 0, 1;
  camera_from_print_ = camera_from_plane * print_from_plane.inverse();
  print_from_normalized_ =
      front_facing_ ? Eigen::Matrix3d(camera_from_print_.inverse()) : Eigen::Matrix3d::Zero();
}

}  // namespace waymark::sim_internal
