#include <waymark/detect/internal/grid_check.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <vector>

#include <waymark/core/bilinear.h>
#include <waymark/core/statistics.h>

namespace waymark::internal {
namespace {

// Samples across a cell boundary: kSamples points kStepCells apart, centred on the boundary.
constexpr int kSamples = 10;
constexpr double kStepCells = 0.1;
// Fewer measured cells than this in a quarter of the grid tell nothing there.
constexpr int kMinCells = 2;
// A quarter's shift may reach 0.1 cell, and at least this (px): a phone photo shrunk without a
// low-pass filter puts every edge on a whole pixel, half a pixel off at worst, and so the border
// that places the grid, which leaves up to a pixel between the two (opencv-doc's ChArUco photos,
// 3 px cells: quarters 0.5 to 0.9 px off on markers that decode cleanly; 0.5 px lost 4 of their
// 26 markers). An occluder's corner moves the grid by more.
constexpr double kMinTolerancePx = 1.0;

}  // namespace

bool cell_edges_agree(const cv::Mat& gray, const Homography& grid_to_image,
                      const MarkerFamily& family, std::uint64_t sampled_code,
                      const CellGreys& greys, const GreyLevels& levels) {
  const GrayImageView image = view_of(gray);
  const int cells = family.grid_cells();
  auto expected_white = [&](int x, int y) {
    return family.is_white(sampled_code, MarkerCell{x, y});
  };
  auto usable = [&](int x, int y) {
    return (greys.at(x, y) > levels.threshold(x + 0.5, y + 0.5)) == expected_white(x, y);
  };
  // The displacement (px, along +normal) of the edge between cell (x, y) and the next cell along
  // `normal`, or nullopt when it cannot be measured.
  auto edge_displacement = [&](int x, int y, const Eigen::Vector2d& normal,
                               double& cell_px) -> std::optional<double> {
    const int nx = x + static_cast<int>(normal.x());
    const int ny = y + static_cast<int>(normal.y());
    const Eigen::Vector2d mid = Eigen::Vector2d(x + 0.5, y + 0.5) + 0.5 * normal;
    // Sampled from the dark cell toward the light one.
    const double to_light = expected_white(nx, ny) ? 1.0 : -1.0;
    // A profile across a shadow edge (the levels' light step) is normalised with the levels of
    // one side only; its edge position would be off.
    if (levels.step) {
      const Eigen::Vector2d a = mid - 0.5 * normal;
      const Eigen::Vector2d b = mid + 0.5 * normal;
      if (levels.step->beyond(a.x(), a.y()) != levels.step->beyond(b.x(), b.y())) {
        return std::nullopt;
      }
    }
    const double black = levels.black_at(mid.x(), mid.y());
    const double white = levels.white_at(mid.x(), mid.y());
    if (white - black <= 0) return std::nullopt;
    // Within a cell the homography is as good as linear (its perspective term changes by far
    // less than 1 % over a cell), so the samples are spaced evenly between the mapped ends.
    const double half_span = 0.5 * (kSamples - 1) * kStepCells;
    const Eigen::Vector2d first = grid_to_image.map(mid - to_light * half_span * normal);
    const Eigen::Vector2d last = grid_to_image.map(mid + to_light * half_span * normal);
    double area = 0;
    for (int k = 0; k < kSamples; ++k) {
      const Eigen::Vector2d p = first + (last - first) * (static_cast<double>(k) / (kSamples - 1));
      const std::optional<double> grey = bilinear_or_none(image, p.x(), p.y());
      if (!grey) return std::nullopt;
      area += (*grey - black) / (white - black);
    }
    // The step at e cells from the boundary leaves (last sample - e) / step + 0.5 samples on the
    // light side.
    const double e_cells = 0.5 * (kSamples - 1) * kStepCells + 0.5 * kStepCells - kStepCells * area;
    cell_px = (last - first).norm() / (2 * half_span);
    return to_light * e_cells * cell_px;
  };
  // Blur moves both edges of a lone cell toward (or away from) its centre, by the same amount;
  // a distorted grid moves them the same way. So a cell whose two neighbours along an axis both
  // differ from it gives the grid's shift there as the mean of its two edges' displacements,
  // free of blur. shifts[quarter][axis], px.
  std::array<std::array<std::vector<double>, 2>, 4> shifts;
  double cell_px_sum = 0;
  int measured = 0;
  for (int y = 0; y < cells; ++y) {
    for (int x = 0; x < cells; ++x) {
      if (!usable(x, y)) continue;
      for (int axis = 0; axis < 2; ++axis) {
        const Eigen::Vector2d normal = axis == 0 ? Eigen::Vector2d(1, 0) : Eigen::Vector2d(0, 1);
        const int bx = x - static_cast<int>(normal.x());
        const int by = y - static_cast<int>(normal.y());
        const int ax = x + static_cast<int>(normal.x());
        const int ay = y + static_cast<int>(normal.y());
        if (bx < 0 || by < 0 || ax >= cells || ay >= cells) continue;
        const bool white = expected_white(x, y);
        if (expected_white(bx, by) == white || expected_white(ax, ay) == white) continue;
        if (!usable(bx, by) || !usable(ax, ay)) continue;
        double before_px = 0;
        double after_px = 0;
        const std::optional<double> before = edge_displacement(bx, by, normal, before_px);
        const std::optional<double> after = edge_displacement(x, y, normal, after_px);
        if (!before || !after) continue;
        const int quarter = (x + 0.5 < 0.5 * cells ? 0 : 1) + (y + 0.5 < 0.5 * cells ? 0 : 2);
        shifts[static_cast<std::size_t>(quarter)][static_cast<std::size_t>(axis)].push_back(
            0.5 * (*before + *after));
        cell_px_sum += before_px + after_px;
        measured += 2;
      }
    }
  }
  if (measured == 0) return true;
  const double tolerance_px = std::max(kMinTolerancePx, 0.1 * cell_px_sum / measured);
  for (const auto& quarter : shifts) {
    for (const std::vector<double>& along_axis : quarter) {
      if (static_cast<int>(along_axis.size()) < kMinCells) continue;
      if (std::abs(median(along_axis)) > tolerance_px) return false;
    }
  }
  return true;
}

}  // namespace waymark::internal
