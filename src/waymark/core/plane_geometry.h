#pragma once
// Small plane geometry on image or page points, worded once for every module.

#include <cstddef>
#include <span>

#include <Eigen/Core>

namespace waymark {

// The z component of the cross product of two plane vectors: positive when b is turned
// counter-clockwise from a in x-right, y-up axes (clockwise on an image, whose y points down).
inline double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// The signed area of a simple polygon (shoelace formula), the sign of cross2's turn. Sums from
// the closing edge (last -> first) on, so the rounding is the same wherever it is used.
inline double signed_polygon_area(std::span<const Eigen::Vector2d> polygon) {
  if (polygon.size() < 3) return 0;
  double twice = cross2(polygon.back(), polygon.front());
  for (std::size_t i = 0; i + 1 < polygon.size(); ++i) twice += cross2(polygon[i], polygon[i + 1]);
  return 0.5 * twice;
}

}  // namespace waymark
