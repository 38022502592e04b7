#include <waymark/detect/internal/line_fit.h>

#include <cmath>

#include <Eigen/Eigenvalues>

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
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector2d& p : points) {
    const Eigen::Vector2d d = p - mean;
    scatter += d * d.transpose();
  }
  if (scatter.trace() <= 1e-12) return std::nullopt;
  // The normal is the direction of least spread: the eigenvector of the smaller eigenvalue.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(scatter);
  Line2 line;
  line.normal = solver.eigenvectors().col(0).normalized();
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
