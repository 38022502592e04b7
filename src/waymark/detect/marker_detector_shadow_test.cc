// A shadow edge across a marker (sim/marker_views.h, MarkerStressors::shadow_edge): the markers
// are found with exact corners, and the two stages that used to lose them are checked on their
// own: the threshold must not join a black square to the shadowed side of a shadow edge, and the
// cell levels must model the step in the light (and not mistake a gradient for one).
#include <waymark/detect/marker_detector.h>

#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <waymark/detect/internal/grey_levels.h>
#include <waymark/detect/internal/threshold.h>
#include <waymark/detect/rendered_markers_test.h>
#include <waymark/sim/marker_views.h>

namespace waymark {
namespace {

// Seeded views on plain paper, three markers of 40..80 px each crossed by a shadow edge that
// keeps 40..70 % of the light. Before shadow-aware thresholding 21 of these 36 markers were
// found; now 33.
TEST(MarkerDetectorShadow, MarkersCrossedByAShadowEdgeAreFoundWithExactCorners) {
  MarkerViewSpec spec;
  spec.markers_per_image = 3;
  spec.min_side_px = 40;
  spec.max_side_px = 80;
  spec.background = MarkerViewSpec::BackgroundKind::kUniform;
  spec.stressors.shadow_edge = true;
  spec.stressors.noise_sigma_grey = 1.5;
  const test::Score score = test::score_views(spec, 12, 777);
  EXPECT_GE(score.recall(), 0.85) << score.found << " of " << score.markers << " found";
  EXPECT_LE(score.rmse_px(), 0.1);
  EXPECT_EQ(score.false_positives, 0);
  EXPECT_EQ(score.off_by_more_than_1px, 0);
}

// Paper (230) with a black square (20) of 40 px, and a shadow keeping 45 % of the light over the
// image's lower part, its edge crossing the square: the square's dark component must stay the
// square (plus a fringe of up to 2 px where paper in the shadow slopes down to the ink), not run
// out along the shadow edge.
TEST(MarkerDetectorShadow, ThresholdKeepsABlackSquareApartFromAShadowEdge) {
  constexpr int kSize = 160;
  constexpr int kSquareLo = 60;
  constexpr int kSquareHi = 100;
  for (const double edge_y : {75.0, 80.5, 91.25}) {
    SCOPED_TRACE(edge_y);
    cv::Mat gray(kSize, kSize, CV_8UC1);
    for (int y = 0; y < kSize; ++y) {
      for (int x = 0; x < kSize; ++x) {
        const bool ink = x >= kSquareLo && x < kSquareHi && y >= kSquareLo && y < kSquareHi;
        // The shadow edge slants a little, as a real one would.
        const bool shadowed = y + 0.1 * (x - kSize / 2) > edge_y;
        gray.at<std::uint8_t>(y, x) =
            static_cast<std::uint8_t>((ink ? 20.0 : 230.0) * (shadowed ? 0.45 : 1.0) + 0.5);
      }
    }
    const cv::Mat mask = internal::dark_mask(gray, 20);
    cv::Mat labels;
    cv::Mat stats;
    cv::Mat centroids;
    cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8);
    const int square = labels.at<int>(kSquareLo + 2, kSquareLo + 2);
    ASSERT_NE(square, 0) << "the square's corner is not dark";
    EXPECT_EQ(labels.at<int>(kSquareHi - 3, kSquareHi - 3), square) << "the square is split";
    EXPECT_GE(stats.at<int>(square, cv::CC_STAT_LEFT), kSquareLo - 2);
    EXPECT_GE(stats.at<int>(square, cv::CC_STAT_TOP), kSquareLo - 2);
    EXPECT_LE(stats.at<int>(square, cv::CC_STAT_WIDTH), kSquareHi - kSquareLo + 4);
    EXPECT_LE(stats.at<int>(square, cv::CC_STAT_HEIGHT), kSquareHi - kSquareLo + 4);
  }
}

// The quiet-zone ring of an 8-cell marker: cells x, y in [-1, 8] on the ring's border.
std::vector<internal::LevelSample> quiet_ring(double (*grey_at)(double x, double y)) {
  std::vector<internal::LevelSample> ring;
  for (int y = -1; y <= 8; ++y) {
    for (int x = -1; x <= 8; ++x) {
      if (x != -1 && x != 8 && y != -1 && y != 8) continue;
      ring.push_back({x + 0.5, y + 0.5, grey_at(x + 0.5, y + 0.5)});
    }
  }
  return ring;
}

// The search over the ring's cell centres, as a decoder sets it up for its white references.
internal::LightStepSearch ring_search() {
  std::vector<Eigen::Vector2d> positions;
  for (const internal::LevelSample& s : quiet_ring([](double, double) { return 0.0; })) {
    positions.emplace_back(s.x, s.y);
  }
  return internal::LightStepSearch(positions);
}

TEST(MarkerDetectorShadow, LightStepIsFoundAcrossAShadowEdgeAndNotInAGradient) {
  const internal::LightStepSearch search = ring_search();
  // A shadow keeping half the light beyond the line x + y = 7 (through the grid's centre at 45
  // degrees), on top of a mild gradient.
  const auto shadowed = [](double x, double y) {
    return (200.0 + 2.0 * x) * (x + y > 7 ? 0.5 : 1.0);
  };
  const std::optional<internal::LightStep> step = search.find(quiet_ring(shadowed), 10);
  ASSERT_TRUE(step.has_value());
  // The line found separates every ring cell as the shadow does.
  for (const internal::LevelSample& s : quiet_ring(shadowed)) {
    const bool in_shadow = s.x + s.y > 7;
    const bool dim_side = step->beyond(s.x, s.y) == step->beyond(8.5, 8.5);
    EXPECT_EQ(dim_side, in_shadow) << s.x << ", " << s.y;
  }
  Eigen::Vector3d plane;
  double step_grey = 0;
  ASSERT_TRUE(internal::fit_level(quiet_ring(shadowed), &*step, plane, step_grey));
  EXPECT_NEAR(std::abs(step_grey), 100, 15);

  // A strong gradient alone (60 grey levels across the ring), with a little noise, is a plane, not
  // a step.
  const auto gradient = [](double x, double y) {
    return 150.0 + 4.0 * x + 2.0 * y + 3.0 * (static_cast<int>(3 * x + 5 * y + 8) % 3 - 1);
  };
  EXPECT_FALSE(search.find(quiet_ring(gradient), 10).has_value());
}

TEST(MarkerDetectorShadow, LightStepSearchRefusesCellsOtherThanItsOwn) {
  const internal::LightStepSearch search = ring_search();
  std::vector<internal::LevelSample> fewer = quiet_ring([](double, double) { return 200.0; });
  fewer.pop_back();
  EXPECT_THROW(search.find(fewer, 10), std::logic_error);
}

}  // namespace
}  // namespace waymark
