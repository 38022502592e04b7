#include <waymark/detect/internal/contour_hull.h>

#include <algorithm>
#include <cstdint>

namespace waymark::internal {
namespace {

// Twice the signed area of the triangle o, a, b: positive when o -> a -> b turns clockwise on
// screen.
std::int64_t turn(const cv::Point& o, const cv::Point& a, const cv::Point& b) {
  return static_cast<std::int64_t>(a.x - o.x) * (b.y - o.y) -
         static_cast<std::int64_t>(a.y - o.y) * (b.x - o.x);
}

}  // namespace

void contour_hull(std::span<const cv::Point> contour, std::vector<int>& hull) {
  hull.clear();
  if (contour.empty()) return;
  const auto [lowest, highest] =
      std::minmax_element(contour.begin(), contour.end(),
                          [](const cv::Point& a, const cv::Point& b) { return a.y < b.y; });
  const int first_row = lowest->y;
  const std::size_t rows = static_cast<std::size_t>(highest->y - first_row + 1);
  // Each row's leftmost and rightmost point (-1: the row holds none).
  std::vector<int> left(rows, -1);
  std::vector<int> right(rows, -1);
  for (std::size_t i = 0; i < contour.size(); ++i) {
    const cv::Point& p = contour[i];
    const std::size_t row = static_cast<std::size_t>(p.y - first_row);
    const int index = static_cast<int>(i);
    if (left[row] < 0 || p.x < contour[static_cast<std::size_t>(left[row])].x) left[row] = index;
    if (right[row] < 0 || p.x > contour[static_cast<std::size_t>(right[row])].x) right[row] = index;
  }
  // The candidates in (y, x) order.
  std::vector<int> sorted;
  sorted.reserve(2 * rows);
  for (std::size_t row = 0; row < rows; ++row) {
    if (left[row] < 0) continue;
    sorted.push_back(left[row]);
    if (contour[static_cast<std::size_t>(right[row])].x !=
        contour[static_cast<std::size_t>(left[row])].x) {
      sorted.push_back(right[row]);
    }
  }
  if (sorted.size() < 3) {
    hull = sorted;
    return;
  }
  // Andrew's monotone chain over the (y, x) order: down the right side, then back up the left,
  // dropping every vertex that does not turn clockwise.
  auto at = [&](int index) -> const cv::Point& { return contour[static_cast<std::size_t>(index)]; };
  auto extend = [&](int index, std::size_t keep) {
    while (hull.size() > keep && turn(at(hull[hull.size() - 2]), at(hull.back()), at(index)) <= 0) {
      hull.pop_back();
    }
    hull.push_back(index);
  };
  for (const int index : sorted) extend(index, 1);
  const std::size_t right_side = hull.size();
  for (std::size_t k = sorted.size() - 1; k-- > 0;) extend(sorted[k], right_side);
  hull.pop_back();  // the first point again
}

}  // namespace waymark::internal
