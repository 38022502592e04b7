// The whole-pattern fit (internal/pattern_refinement.h) on rendered markers with exact truth:
// from a start off by a fraction of a pixel it lands on the true corners, it measures the blur,
// and it refuses what it must not fit.
#include <waymark/detect/internal/pattern_refinement.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <waymark/sim/marker_views.h>

namespace waymark::internal {
namespace {

using Corners = std::array<Eigen::Vector2d, 4>;

Homography grid_to_image(const Corners& corners, int cells) {
  const double g = cells;
  const std::optional<Homography> h = Homography::from_points(
      {Eigen::Vector2d(0, 0), Eigen::Vector2d(g, 0), Eigen::Vector2d(g, g), Eigen::Vector2d(0, g)},
      corners);
  EXPECT_TRUE(h.has_value());
  return h.value_or(Homography());
}

struct Outcome {
  int markers = 0;
  int fitted = 0;
  double start_squared_sum = 0;
  double fitted_squared_sum = 0;
  int fitted_corners = 0;
  double sigma_sum_px = 0;

  double start_rmse_px() const { return std::sqrt(start_squared_sum / (4.0 * markers)); }
  double fitted_rmse_px() const { return std::sqrt(fitted_squared_sum / fitted_corners); }
  double mean_sigma_px() const { return sigma_sum_px / fitted; }
};

// Each marker of `views` views fitted from its true corners moved by up to `offset_px` each way
// (uniform, seeded); the truth's grid orientation is the printed one, so the sampled code is the
// id's own code. The fit is told the noise the views were rendered with.
Outcome fit_views(const MarkerViewSpec& spec, int views, std::uint64_t seed, double offset_px) {
  std::mt19937 rng(static_cast<std::uint32_t>(seed));
  std::uniform_real_distribution<double> offset(-offset_px, offset_px);
  Outcome outcome;
  for (int v = 0; v < views; ++v) {
    const MarkerView view = random_marker_view(spec, seed + static_cast<std::uint64_t>(v));
    for (const MarkerTruth& truth : view.markers) {
      const int cells = truth.family->grid_cells();
      Corners start = truth.corners_px;
      for (Eigen::Vector2d& c : start) c += Eigen::Vector2d(offset(rng), offset(rng));
      ++outcome.markers;
      for (int k = 0; k < 4; ++k) {
        outcome.start_squared_sum += (start[k] - truth.corners_px[k]).squaredNorm();
      }
      const std::optional<PatternFit> fit =
          refine_pattern(view.rendered.gray, grid_to_image(start, cells), *truth.family,
                         truth.family->code(truth.id), 0.3, spec.stressors.noise_sigma_grey);
      if (!fit) continue;
      ++outcome.fitted;
      outcome.sigma_sum_px += fit->blur_sigma_px;
      EXPECT_LT(fit->rms_after_grey, fit->rms_before_grey);
      const Corners fitted = fit->grid_to_image.map_square(cells);
      for (int k = 0; k < 4; ++k) {
        outcome.fitted_squared_sum += (fitted[k] - truth.corners_px[k]).squaredNorm();
        ++outcome.fitted_corners;
      }
    }
  }
  return outcome;
}

MarkerViewSpec small_markers() {
  MarkerViewSpec spec;
  spec.markers_per_image = 8;
  spec.min_side_px = 10;
  spec.max_side_px = 20;
  spec.stressors.noise_sigma_grey = 1.5;
  return spec;
}

TEST(PatternRefinement, SmallMarkersLandOnTheTrueCornersFromAStartAQuarterPixelOff) {
  // The border's four side lines alone give 0.08..0.2 px here (bench/markers, 10-20 px).
  const Outcome outcome = fit_views(small_markers(), 4, 11, 0.25);
  EXPECT_GT(outcome.start_rmse_px(), 0.12);
  EXPECT_GE(outcome.fitted, outcome.markers * 9 / 10);
  EXPECT_LT(outcome.fitted_rmse_px(), 0.025);
}

TEST(PatternRefinement, TinyMarkersAreFittedOnEveryPixel) {
  // Under 12 px a checkerboard half of the pixels would leave about 0.03 px here.
  MarkerViewSpec spec = small_markers();
  spec.max_side_px = 12;
  const Outcome outcome = fit_views(spec, 4, 12, 0.25);
  EXPECT_GT(outcome.start_rmse_px(), 0.12);
  EXPECT_GE(outcome.fitted, outcome.markers * 9 / 10);
  EXPECT_LT(outcome.fitted_rmse_px(), 0.025);
}

TEST(PatternRefinement, SeveralFamiliesIncludingAReversedBorder) {
  MarkerViewSpec spec = small_markers();
  spec.families = {"apriltag_41h12", "aruco_4x4_50", "apriltag_36h11"};
  spec.markers_per_image = 6;
  spec.min_side_px = 14;
  spec.max_side_px = 24;
  const Outcome outcome = fit_views(spec, 3, 21, 0.25);
  EXPECT_GE(outcome.fitted, outcome.markers * 9 / 10);
  EXPECT_LT(outcome.fitted_rmse_px(), 0.04);
}

TEST(PatternRefinement, MeasuresTheBlur) {
  MarkerViewSpec spec = small_markers();
  spec.markers_per_image = 4;
  spec.min_side_px = 20;
  spec.max_side_px = 30;
  spec.stressors.gaussian_blur_sigma_px = 1.0;
  const Outcome outcome = fit_views(spec, 3, 31, 0.25);
  EXPECT_GE(outcome.fitted, outcome.markers * 9 / 10);
  EXPECT_LT(outcome.fitted_rmse_px(), 0.05);
  // The lens's sigma 1 and the pixel's area (variance 1/12 px^2): sqrt(1 + 1/12) = 1.04 px.
  EXPECT_NEAR(outcome.mean_sigma_px(), 1.04, 0.06);
}

TEST(PatternRefinement, LargerMarkersBlurredMoreStartFromTheirBlur) {
  // From a start at a sharp lens's sigma (0.4 px) such fits often stall with the blur half way
  // (17 of 24 fitted here, corner RMSE 0.042 px).
  MarkerViewSpec spec = small_markers();
  spec.markers_per_image = 3;
  spec.min_side_px = 40;
  spec.max_side_px = 60;
  spec.stressors.gaussian_blur_sigma_px = 1.5;
  const Outcome outcome = fit_views(spec, 8, 35, 0.1);
  EXPECT_GE(outcome.fitted, outcome.markers * 9 / 10);
  EXPECT_LT(outcome.fitted_rmse_px(), 0.036);
  // sqrt(1.5^2 + 1/12) = 1.53 px.
  EXPECT_NEAR(outcome.mean_sigma_px(), 1.53, 0.05);
}

TEST(PatternRefinement, RefusesAMotionBlurItsModelCannotExplain) {
  // A 6 px box along one direction leaves residuals far above the noise: the grid such a fit
  // finds is pulled, and the caller keeps its edge-refined start instead.
  MarkerViewSpec spec = small_markers();
  spec.markers_per_image = 3;
  spec.min_side_px = 40;
  spec.max_side_px = 60;
  spec.stressors.motion_blur_px = 6;
  const Outcome outcome = fit_views(spec, 4, 36, 0.25);
  EXPECT_LE(outcome.fitted, outcome.markers / 4);
}

TEST(PatternRefinement, RefusesToMoveACornerFurtherThanAllowed) {
  // Started half a cell off, the fit finds the grid but would move the corners too far.
  MarkerViewSpec spec = small_markers();
  spec.markers_per_image = 4;
  spec.min_side_px = 16;
  spec.max_side_px = 20;
  const MarkerView view = random_marker_view(spec, 41);
  for (const MarkerTruth& truth : view.markers) {
    const int cells = truth.family->grid_cells();
    Corners start = truth.corners_px;
    const Eigen::Vector2d half_cell = 0.5 * (start[1] - start[0]) / cells;
    for (Eigen::Vector2d& c : start) c += half_cell;
    EXPECT_FALSE(refine_pattern(view.rendered.gray, grid_to_image(start, cells), *truth.family,
                                truth.family->code(truth.id), 0.3, spec.stressors.noise_sigma_grey)
                     .has_value());
  }
}

TEST(PatternRefinement, FindsNothingToFitOnAFlatImage) {
  cv::Mat flat(120, 160, CV_8UC1);
  cv::RNG rng(51);
  rng.fill(flat, cv::RNG::NORMAL, 128, 2);
  const MarkerFamily& family = marker_family("apriltag_36h11");
  const Corners start = {Eigen::Vector2d(60, 40), Eigen::Vector2d(76, 40), Eigen::Vector2d(76, 56),
                         Eigen::Vector2d(60, 56)};
  EXPECT_FALSE(refine_pattern(flat, grid_to_image(start, family.grid_cells()), family,
                              family.code(0), 0.3, 2)
                   .has_value());
}

}  // namespace
}  // namespace waymark::internal
