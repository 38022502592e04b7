#include <waymark/detect/internal/cell_sampling.h>

#include <algorithm>

#include <waymark/core/bilinear.h>

namespace waymark::internal {

std::optional<CellGreys> sample_cells(const cv::Mat& gray, const Homography& grid_to_image,
                                      int cells, bool quiet_ring) {
  const GrayImageView image = view_of(gray);
  static constexpr double kOffsets[5][2] = {
      {0, 0}, {-0.2, -0.2}, {0.2, -0.2}, {0.2, 0.2}, {-0.2, 0.2}};
  CellGreys greys(cells);
  const int first = quiet_ring ? -1 : 0;
  const int last = quiet_ring ? cells : cells - 1;
  for (int y = first; y <= last; ++y) {
    for (int x = first; x <= last; ++x) {
      double sum = 0;
      double lo = 255;
      double hi = 0;
      // The homography is as good as affine within a cell: three mappings give all five points.
      const Eigen::Vector2d centre = grid_to_image.map(Eigen::Vector2d(x + 0.5, y + 0.5));
      const Eigen::Vector2d along_x =
          (grid_to_image.map(Eigen::Vector2d(x + 0.7, y + 0.5)) - centre) / 0.2;
      const Eigen::Vector2d along_y =
          (grid_to_image.map(Eigen::Vector2d(x + 0.5, y + 0.7)) - centre) / 0.2;
      for (const auto& o : kOffsets) {
        const Eigen::Vector2d p = centre + o[0] * along_x + o[1] * along_y;
        const std::optional<double> grey = bilinear_or_none(image, p.x(), p.y());
        if (!grey) return std::nullopt;
        sum += *grey;
        lo = std::min(lo, *grey);
        hi = std::max(hi, *grey);
      }
      greys.at(x, y) = sum / 5.0;
      greys.spread(x, y) = hi - lo;
    }
  }
  return greys;
}

}  // namespace waymark::internal
