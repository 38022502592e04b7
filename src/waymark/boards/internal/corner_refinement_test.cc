#include <waymark/boards/internal/corner_refinement.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>

#include <gtest/gtest.h>
#include <opencv2/core/mat.hpp>

#include <waymark/core/image_view.h>

namespace waymark::internal {
namespace {

// A sharp X-junction at `corner_px`, its edges turned by `angle_rad` from the pixel axes, blurred
// by a Gaussian of `blur_px` and sampled at the pixel centres: in the junction's own frame an
// X-junction blurred by an isotropic Gaussian is exactly F(u) F(v) + (1 - F(u)) (1 - F(v)), with
// F the Gaussian's cumulative distribution, so the truth is exact to the grey levels' rounding.
cv::Mat blurred_x_junction(const Eigen::Vector2d& corner_px, double angle_rad, double blur_px,
                           int size_px) {
  constexpr double kDark = 40, kBright = 210;
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  const auto cdf = [&](double t) { return 0.5 * std::erfc(-t / (blur_px * std::sqrt(2.0))); };
  cv::Mat image(size_px, size_px, CV_8UC1);
  for (int y = 0; y < size_px; ++y) {
    for (int x = 0; x < size_px; ++x) {
      const double dx = x - corner_px.x(), dy = y - corner_px.y();
      const double fu = cdf(c * dx + s * dy), fv = cdf(-s * dx + c * dy);
      const double bright = fu * fv + (1 - fu) * (1 - fv);
      image.at<std::uint8_t>(y, x) =
          static_cast<std::uint8_t>(std::lround(kDark + (kBright - kDark) * bright));
    }
  }
  return image;
}

// The largest refinement error over corners at every eighth of a pixel in x and y, started
// 0.7 px away.
double largest_error_over_phases_px(double angle_rad, double blur_px, int half_window_px) {
  CornerRefiner refiner;
  CornerRefinementOptions options;
  options.half_window_px = half_window_px;
  double largest = 0;
  for (int i = 0; i < 8; ++i) {
    for (int j = 0; j < 8; ++j) {
      const Eigen::Vector2d corner_px(20 + i / 8.0, 20 + j / 8.0);
      const cv::Mat image = blurred_x_junction(corner_px, angle_rad, blur_px, 41);
      const std::optional<Eigen::Vector2d> refined =
          refiner.refine(view_of(image), corner_px + Eigen::Vector2d(0.5, -0.5), options);
      if (!refined) return INFINITY;
      largest = std::max(largest, (*refined - corner_px).norm());
    }
  }
  return largest;
}

// Edges close to the pixel axes see every pixel along them at the same sub-pixel phase, so a
// gradient that undersamples a sharp edge biases the corner coherently towards the pixel grid
// (on Sobel of the raw pixels: 0.035 px for a 0.5 px blur). This is
// the case that set the ChArUco bench's 95th percentile.
TEST(CornerRefiner, SharpEdgesNearThePixelAxesAreNotDrawnToThePixelGrid) {
  for (const double angle_deg : {0.0, 1.0, 3.0}) {
    for (const double blur_px : {0.5, 0.7}) {
      EXPECT_LT(largest_error_over_phases_px(angle_deg * M_PI / 180, blur_px, 6), 0.02)
          << angle_deg << " deg, blur " << blur_px << " px";
    }
  }
}

// Diagonal edges see every phase along them and average it out, on any gradient.
TEST(CornerRefiner, DiagonalEdgesAreFoundToAHundredthOfAPixel) {
  for (const double blur_px : {0.5, 1.0, 2.0}) {
    EXPECT_LT(largest_error_over_phases_px(M_PI / 6, blur_px, 8), 0.01) << blur_px;
  }
}

TEST(CornerRefiner, FindsTheCornerNearTheImageBorder) {
  // The gradient needs two pixels beside every window pixel; a window clipped by the border
  // still finds the corner.
  const Eigen::Vector2d corner_px(4.3, 4.6);
  const cv::Mat image = blurred_x_junction(corner_px, 0.4, 0.8, 30);
  CornerRefiner refiner;
  CornerRefinementOptions options;
  options.half_window_px = 3;
  const std::optional<Eigen::Vector2d> refined =
      refiner.refine(view_of(image), corner_px + Eigen::Vector2d(0.4, 0.3), options);
  ASSERT_TRUE(refined.has_value());
  EXPECT_LT((*refined - corner_px).norm(), 0.05);
}

TEST(CornerRefiner, GivesNothingOnAFlatPatchOrASingleEdge) {
  CornerRefiner refiner;
  const cv::Mat flat(30, 30, CV_8UC1, cv::Scalar(128));
  EXPECT_FALSE(refiner.refine(view_of(flat), {15, 15}, {}).has_value());
  cv::Mat edge(30, 30, CV_8UC1, cv::Scalar(40));
  edge.colRange(15, 30).setTo(210);
  EXPECT_FALSE(refiner.refine(view_of(edge), {15.2, 14.8}, {}).has_value());
}

}  // namespace
}  // namespace waymark::internal
