#include <waymark/detect/internal/line_fit.h>

#include <cmath>

namespace waymark::internal {

Line2 Line2::through(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = (b - a).normalized();
  Line2 line;
  line.normal = Eigen::Vector2d(-d.y(), d.x());
  line.offset = line.normal.dot(a);
  return line;
}

std::optional<Line2> fit_line(std::span<const Eigen::Vector2d> points) {
  if (points.size() < 2) return std::nullopt;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  double xx = 0;
  double xy = 0;
  double yy = 0;
  for (const Eigen::Vector2d& p : points) {
    const Eigen::Vector2d d = p - mean;
    xx += d.x() * d.x();
    xy += d.x() * d.y();
    yy += d.y() * d.y();
  }
  if (xx + yy <= 1e-12) return std::nullopt;
  // The normal is the direction of least spread: the eigenvector of the scatter's smaller
  // eigenvalue, in closed form (an iterative 2x2 eigensolver cost as much as the rest of a side's
  // measurement). Of the two forms of that eigenvector, the longer one is the well-conditioned one:
  // along a nearly axis-aligned line the other is the difference of two nearly equal numbers.
  const double half_difference = 0.5 * (xx - yy);
  const double smaller = 0.5 * (xx + yy) - std::sqrt(half_difference * half_difference + xy * xy);
  const Eigen::Vector2d from_x(xy, smaller - xx);
  const Eigen::Vector2d from_y(smaller - yy, xy);
  const Eigen::Vector2d longer = from_x.squaredNorm() >= from_y.squaredNorm() ? from_x : from_y;
  Line2 line;
  // Equal spread every way (no direction is a line's) gives no vector: any normal will do.
  line.normal = longer.squaredNorm() > 0 ? longer.normalized() : Eigen::Vector2d::UnitX();
  line.offset = line.normal.dot(mean);
  return line;
}

std::optional<Eigen::Vector2d> intersect(const Line2& a, const Line2& b) {
  const double det = a.normal.x() * b.normal.y() - a.normal.y() * b.normal.x();
  if (std::abs(det) < 1e-9) return std::nullopt;
  return Eigen::Vector2d((a.offset * b.normal.y() - a.normal.y() * b.offset) / det,
                         (a.normal.x() * b.offset - a.offset * b.normal.x()) / det);
}

}  // namespace waymark::internal
