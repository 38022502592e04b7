#include <waymark/calib/sharpness.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <waymark/core/error.h>
#include <waymark/core/statistics.h>

namespace waymark {
namespace {

constexpr double kStepPx = 0.25;    // sampling step along the profile across an edge
constexpr double kSlopeSpanPx = 1;  // the slope is a difference over this span (noise)

// Bilinear sample; the caller keeps `p` at least one pixel inside the image.
double sample(const cv::Mat& gray, const Eigen::Vector2d& p) {
  const int x0 = static_cast<int>(std::floor(p.x()));
  const int y0 = static_cast<int>(std::floor(p.y()));
  const double fx = p.x() - x0;
  const double fy = p.y() - y0;
  const auto at = [&](int x, int y) { return static_cast<double>(gray.at<std::uint8_t>(y, x)); };
  return (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x0 + 1, y0)) +
         fy * ((1 - fx) * at(x0, y0 + 1) + fx * at(x0 + 1, y0 + 1));
}

bool inside(const cv::Mat& gray, const Eigen::Vector2d& p) {
  return p.x() >= 0 && p.y() >= 0 && p.x() < gray.cols - 1 && p.y() < gray.rows - 1;
}

// Blur sigma of the edge crossing the segment a-b at its midpoint, or -1 when unmeasurable.
double edge_blur_px(const cv::Mat& gray, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const double side = (b - a).norm();
  // The profile reaches 0.35 of a square to each side, clear of the neighbouring corners.
  const double half = 0.35 * side;
  if (half < 2.5) return -1;
  const Eigen::Vector2d mid = 0.5 * (a + b);
  const Eigen::Vector2d across = Eigen::Vector2d(-(b - a).y(), (b - a).x()) / side;
  if (!inside(gray, mid + half * across) || !inside(gray, mid - half * across)) return -1;
  std::vector<double> profile;
  for (double t = -half; t <= half + 1e-9; t += kStepPx)
    profile.push_back(sample(gray, mid + t * across));
  const int n = static_cast<int>(profile.size());
  const int span = static_cast<int>(std::lround(kSlopeSpanPx / kStepPx));
  const int plateau = std::max(1, n / 5);
  double low_side = 0, high_side = 0;
  for (int i = 0; i < plateau; ++i) {
    low_side += profile[i];
    high_side += profile[n - 1 - i];
  }
  const double contrast = std::abs(high_side - low_side) / plateau;
  if (contrast < 10) return -1;  // grey levels: too faint to measure
  double max_slope = 0;
  for (int i = 0; i + span < n; ++i) {
    max_slope = std::max(max_slope, std::abs(profile[i + span] - profile[i]) / kSlopeSpanPx);
  }
  if (max_slope <= 0) return -1;
  return contrast / (std::sqrt(2 * std::numbers::pi) * max_slope);
}

}  // namespace

double estimate_edge_blur_px(const cv::Mat& gray, const CheckerboardGrid& grid,
                             const std::vector<Eigen::Vector2d>& corners_px) {
  if (gray.type() != CV_8UC1) {
    throw InvalidArgument("edge blur needs an 8-bit grayscale image");
  }
  if (static_cast<int>(corners_px.size()) != grid.corner_count()) {
    throw InvalidArgument("edge blur needs all " + std::to_string(grid.corner_count()) +
                          " corners of the board " + grid.describe() + ", got " +
                          std::to_string(corners_px.size()));
  }
  std::vector<double> blurs;
  for (int row = 0; row < grid.rows; ++row) {
    for (int col = 0; col < grid.cols; ++col) {
      const Eigen::Vector2d& c = corners_px[row * grid.cols + col];
      if (col + 1 < grid.cols)
        blurs.push_back(edge_blur_px(gray, c, corners_px[row * grid.cols + col + 1]));
      if (row + 1 < grid.rows)
        blurs.push_back(edge_blur_px(gray, c, corners_px[(row + 1) * grid.cols + col]));
    }
  }
  std::erase_if(blurs, [](double b) { return b < 0; });
  if (blurs.empty()) return -1;
  return upper_median(blurs);
}

}  // namespace waymark
