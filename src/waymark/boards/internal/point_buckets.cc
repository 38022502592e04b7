#include <waymark/boards/internal/point_buckets.h>

namespace waymark::internal {

PointBuckets::PointBuckets(const std::vector<Eigen::Vector2d>& points, double cell_px, int width,
                           int height)
    : points_(points),
      cell_px_(cell_px),
      cells_x_(std::max(1, static_cast<int>(std::ceil(width / cell_px)))),
      cells_y_(std::max(1, static_cast<int>(std::ceil(height / cell_px)))) {
  // Counting sort by cell: one pass to count, one to place.
  const int cell_count = cells_x_ * cells_y_;
  cell_start_.assign(cell_count + 1, 0);
  std::vector<int> cell_of(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    cell_of[i] = cell_y(points[i].y()) * cells_x_ + cell_x(points[i].x());
    ++cell_start_[cell_of[i] + 1];
  }
  for (int c = 0; c < cell_count; ++c) cell_start_[c + 1] += cell_start_[c];
  order_.resize(points.size());
  std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < points.size(); ++i) order_[fill[cell_of[i]]++] = static_cast<int>(i);
}

}  // namespace waymark::internal
