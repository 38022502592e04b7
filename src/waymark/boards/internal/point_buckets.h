#pragma once
// A uniform bucket grid over image points, for "nearest point near a predicted position"
// queries while growing a checkerboard grid (each query touches only the few cells its radius
// covers, so growing a grid costs O(corners), not O(corners x candidates)).

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Core>

namespace waymark::internal {

class PointBuckets {
 public:
  // `points` must outlive this index. `cell_px` is the bucket side; `width`/`height` bound the
  // points (points outside are clamped into the border buckets).
  PointBuckets(const std::vector<Eigen::Vector2d>& points, double cell_px, int width, int height);

  // Index of the point nearest to `query` within `radius` for which accept(index) is true, or -1.
  template <class Accept>
  int nearest(const Eigen::Vector2d& query, double radius, Accept accept) const {
    const int x0 = cell_x(query.x() - radius), x1 = cell_x(query.x() + radius);
    const int y0 = cell_y(query.y() - radius), y1 = cell_y(query.y() + radius);
    int best = -1;
    double best_d2 = radius * radius;
    for (int cy = y0; cy <= y1; ++cy) {
      for (int cx = x0; cx <= x1; ++cx) {
        const int cell = cy * cells_x_ + cx;
        for (int k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
          const int index = order_[k];
          const double d2 = (points_[index] - query).squaredNorm();
          if (d2 <= best_d2 && accept(index)) {
            best_d2 = d2;
            best = index;
          }
        }
      }
    }
    return best;
  }

 private:
  int cell_x(double x) const {
    return std::clamp(static_cast<int>(std::floor(x / cell_px_)), 0, cells_x_ - 1);
  }
  int cell_y(double y) const {
    return std::clamp(static_cast<int>(std::floor(y / cell_px_)), 0, cells_y_ - 1);
  }

  const std::vector<Eigen::Vector2d>& points_;
  double cell_px_;
  int cells_x_;
  int cells_y_;
  std::vector<int> cell_start_;  // cells_x_*cells_y_ + 1 offsets into order_
  std::vector<int> order_;       // point indices sorted by cell
};

}  // namespace waymark::internal
