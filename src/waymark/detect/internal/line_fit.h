#pragma once
// Straight lines in the image plane: least-squares fits and intersections, the building block of
// the quad fit and of the sub-pixel corner refinement.

#include <optional>
#include <span>

#include <Eigen/Core>

namespace waymark::internal {

// The line {p : normal . p = offset} with |normal| = 1.
struct Line2 {
  Eigen::Vector2d normal = Eigen::Vector2d::UnitY();
  double offset = 0;

  double signed_distance(const Eigen::Vector2d& p) const { return normal.dot(p) - offset; }
  static Line2 through(const Eigen::Vector2d& a, const Eigen::Vector2d& b);
};

// The total-least-squares line of the points (their principal axis); nullopt for fewer than two
// distinct points.
std::optional<Line2> fit_line(std::span<const Eigen::Vector2d> points);

// Where two lines cross; nullopt when they are (nearly) parallel.
std::optional<Eigen::Vector2d> intersect(const Line2& a, const Line2& b);

}  // namespace waymark::internal
