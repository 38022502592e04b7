#include <waymark/boards/checkerboard_centre.h>

#include <cmath>
#include <string>

#include <Eigen/Geometry>

#include <waymark/core/error.h>

namespace waymark {
namespace {

struct ExtremeCorners {
  Eigen::Vector2d top_left, top_right, bottom_right, bottom_left;
};

template <typename Map>
ExtremeCorners extreme_corners(const CheckerboardGrid& grid,
                               const std::vector<Eigen::Vector2d>& corners_px, Map map) {
  if (static_cast<int>(corners_px.size()) != grid.corner_count()) {
    throw InvalidArgument("checkerboard centre: " + std::to_string(corners_px.size()) +
                          " corners given for a board of " + grid.describe());
  }
  const int last_row = (grid.rows - 1) * grid.cols;
  return {map(corners_px[0]), map(corners_px[grid.cols - 1]),
          map(corners_px[last_row + grid.cols - 1]), map(corners_px[last_row])};
}

std::optional<Eigen::Vector2d> intersect_diagonals(const ExtremeCorners& c) {
  const Eigen::Vector3d d1 = c.top_left.homogeneous().cross(c.bottom_right.homogeneous());
  const Eigen::Vector3d d2 = c.top_right.homogeneous().cross(c.bottom_left.homogeneous());
  const Eigen::Vector3d x = d1.cross(d2);
  // Relative test: x.z() is |d1||d2| sin(angle) up to the coordinates' scale.
  if (std::abs(x.z()) < 1e-12 * d1.norm() * d2.norm()) return std::nullopt;
  return Eigen::Vector2d(x.x() / x.z(), x.y() / x.z());
}

}  // namespace

std::optional<Eigen::Vector2d> checkerboard_centre_px(
    const CheckerboardGrid& grid, const std::vector<Eigen::Vector2d>& corners_px) {
  return intersect_diagonals(
      extreme_corners(grid, corners_px, [](const Eigen::Vector2d& p) { return p; }));
}

std::optional<Eigen::Vector2d> checkerboard_centre_px(
    const CheckerboardGrid& grid, const std::vector<Eigen::Vector2d>& corners_px,
    const Camera& camera) {
  const auto centre_normalized =
      intersect_diagonals(extreme_corners(grid, corners_px, [&](const Eigen::Vector2d& p) {
        return camera.undistort_to_normalized(p);
      }));
  if (!centre_normalized) return std::nullopt;
  return camera.distort_normalized(*centre_normalized);
}

}  // namespace waymark
