#include <waymark/core/homography.h>

#include <cmath>

#include <Eigen/LU>

namespace waymark {

std::optional<Homography> Homography::from_points(const std::array<Eigen::Vector2d, 4>& from,
                                                  const std::array<Eigen::Vector2d, 4>& to) {
  // h33 = 1; two linear equations per correspondence.
  Eigen::Matrix<double, 8, 8> a;
  Eigen::Matrix<double, 8, 1> b;
  for (int k = 0; k < 4; ++k) {
    const double x = from[k].x();
    const double y = from[k].y();
    const double u = to[k].x();
    const double v = to[k].y();
    a.row(2 * k) << x, y, 1, 0, 0, 0, -u * x, -u * y;
    a.row(2 * k + 1) << 0, 0, 0, x, y, 1, -v * x, -v * y;
    b(2 * k) = u;
    b(2 * k + 1) = v;
  }
  const Eigen::FullPivLU<Eigen::Matrix<double, 8, 8>> lu(a);
  if (!lu.isInvertible()) return std::nullopt;
  const Eigen::Matrix<double, 8, 1> h = lu.solve(b);
  if (!h.allFinite()) return std::nullopt;
  Homography homography;
  homography.matrix_ << h(0), h(1), h(2), h(3), h(4), h(5), h(6), h(7), 1.0;
  return homography;
}

}  // namespace waymark
