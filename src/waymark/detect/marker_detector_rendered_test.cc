// Rendered views (sim/marker_views.h, exact ground truth) under what users meet: each condition's
// markers are found at a recall and corner accuracy bound, nothing else is reported, and no marker
// is ever reported with a corner more than 1 px from the truth.
#include <waymark/detect/marker_detector.h>

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include <waymark/detect/rendered_markers_test.h>
#include <waymark/sim/marker_views.h>

namespace waymark {
namespace {

using test::Score;
using test::score_views;

void expect_score(const std::string& what, const Score& score, double min_recall,
                  double max_rmse_px) {
  SCOPED_TRACE(what);
  EXPECT_GE(score.recall(), min_recall) << score.found << " of " << score.markers << " found";
  EXPECT_LE(score.rmse_px(), max_rmse_px);
  EXPECT_EQ(score.false_positives, 0);
  EXPECT_EQ(score.off_by_more_than_1px, 0);
}

MarkerViewSpec four_markers() {
  MarkerViewSpec spec;
  spec.markers_per_image = 4;
  return spec;
}

constexpr int kViews = 8;

TEST(MarkerDetectorRendered, CleanMarkersHaveCornersWithinFourHundredthsOfAPixel) {
  MarkerViewSpec spec = four_markers();
  spec.min_side_px = 30;
  spec.max_side_px = 60;
  expect_score("clean 30-60 px", score_views(spec, kViews, 101), 1.0, 0.04);
}

TEST(MarkerDetectorRendered, StrongTilt) {
  MarkerViewSpec spec = four_markers();
  spec.min_tilt_deg = 60;
  spec.max_tilt_deg = 75;
  spec.min_side_px = 40;
  spec.max_side_px = 100;
  expect_score("tilt 60-75 deg", score_views(spec, kViews, 201), 0.9, 0.3);
}

TEST(MarkerDetectorRendered, SmallMarkers) {
  MarkerViewSpec spec = four_markers();
  spec.min_side_px = 10;
  spec.max_side_px = 20;
  expect_score("10-20 px", score_views(spec, kViews, 301), 0.85, 0.3);
}

// Small markers' corners come from a fit of the whole decoded pattern, every cell edge of it
// (MarkerDetectorOptions::refine_from_pattern); the border's four sides alone give 0.08 px
// at 14-20 px and 0.17 px at 10-14 px here.
TEST(MarkerDetectorRendered, SmallMarkersHaveCornersFromTheirWholePattern) {
  MarkerViewSpec spec = four_markers();
  spec.markers_per_image = 8;
  spec.stressors.noise_sigma_grey = 1.5;
  spec.min_side_px = 14;
  spec.max_side_px = 20;
  expect_score("14-20 px", score_views(spec, kViews, 311), 1.0, 0.03);
  spec.min_side_px = 10;
  spec.max_side_px = 14;
  expect_score("10-14 px", score_views(spec, kViews, 321), 0.8, 0.04);
}

// Border cells under 2 px leave the side profiles no room, and the edge refinement fails on some
// 10-12 px markers; their quads are then decoded from the segmentation's corners and kept only
// once the pattern fit places the grid (on seed 341: 50 of 64 found without that, 53 with it).
// Over four seeds 209 of 256 are found (0.816; 51-53 a seed); the bound of 0.79 (202) leaves
// room for 7 markers of noise and fails if the fallback's 3 in 64 (about 12 here) are lost.
TEST(MarkerDetectorRendered, TinyMarkersAreReadFromTheSegmentationAndFittedToTheirPattern) {
  MarkerViewSpec spec = four_markers();
  spec.markers_per_image = 8;
  spec.stressors.noise_sigma_grey = 1.5;
  spec.min_side_px = 10;
  spec.max_side_px = 12;
  Score total;
  for (const std::uint64_t seed : {341u, 342u, 343u, 344u})
    total += score_views(spec, kViews, seed);
  expect_score("10-12 px, seeds 341-344", total, 0.79, 0.04);
}

// Up to 60 px the pattern fit also corrects the border's sides where blur, noise, JPEG and low
// contrast leave them a tenth of a pixel off; it is refused where its model is wrong (motion blur,
// a highlight), and the sides stay.
TEST(MarkerDetectorRendered, VariedConditionsUpTo60PxHaveCornersFromTheirWholePattern) {
  MarkerViewSpec spec = four_markers();
  spec.conditions = MarkerViewSpec::Conditions::kVaried;
  spec.min_side_px = 20;
  spec.max_side_px = 60;
  spec.max_tilt_deg = 60;
  expect_score("varied, 20-60 px", score_views(spec, 2 * kViews, 1201), 0.8, 0.125);
}

TEST(MarkerDetectorRendered, NoiseAndUnevenLight) {
  // The area estimate of a sharp edge uses only the samples around the step once the side is
  // known to half a pixel (0.06 px over the whole profile).
  MarkerViewSpec noise = four_markers();
  noise.stressors.noise_sigma_grey = 10;
  expect_score("noise sigma 10", score_views(noise, kViews, 401), 0.95, 0.05);
  MarkerViewSpec light = four_markers();
  light.stressors.uneven_light = true;
  expect_score("gradient, low contrast, hot spot", score_views(light, kViews, 601), 0.95, 0.15);
}

// A blurred border's profiles reach into the neighbouring cell edges, which bias an estimate
// integrated over the whole profile (0.27 px under Gaussian blur, 0.26 px and a missed marker under
// motion blur); the top of the gradient's peak is barely touched by them.
TEST(MarkerDetectorRendered, BlurredMarkersKeepSubPixelCorners) {
  MarkerViewSpec gaussian = four_markers();
  gaussian.stressors.gaussian_blur_sigma_px = 1.5;
  expect_score("Gaussian blur sigma 1.5 px", score_views(gaussian, kViews, 501), 1.0, 0.15);
  MarkerViewSpec motion = four_markers();
  motion.stressors.motion_blur_px = 5;
  expect_score("motion blur 5 px", score_views(motion, kViews, 502), 1.0, 0.2);
}

TEST(MarkerDetectorRendered, BorderOcclusionNeverGivesWrongCorners) {
  MarkerViewSpec five = four_markers();
  five.stressors.occluded_border_fraction = 0.05;
  expect_score("5 % of the border covered", score_views(five, 2 * kViews, 701), 0.65, 0.1);
  MarkerViewSpec ten = four_markers();
  ten.stressors.occluded_border_fraction = 0.10;
  expect_score("10 % of the border covered", score_views(ten, 2 * kViews, 801), 0.35, 0.15);
}

TEST(MarkerDetectorRendered, SeveralFamiliesInOnePass) {
  MarkerViewSpec spec = four_markers();
  spec.markers_per_image = 6;
  spec.families = {"apriltag_36h11", "aruco_6x6_250", "apriltag_41h12"};
  spec.min_side_px = 40;
  spec.max_side_px = 70;
  expect_score("36h11 + 6x6_250 + 41h12", score_views(spec, kViews, 901), 1.0, 0.05);
}

TEST(MarkerDetectorRendered, ThreadsGiveIdenticalResults) {
  MarkerViewSpec spec = four_markers();
  spec.markers_per_image = 8;
  spec.min_side_px = 20;
  spec.max_side_px = 40;
  spec.conditions = MarkerViewSpec::Conditions::kVaried;
  const MarkerView view = random_marker_view(spec, 1001);
  MarkerDetectorOptions one;
  MarkerDetectorOptions two;
  two.threads = 2;
  const std::vector<MarkerDetection> a = MarkerDetector(one).detect(view_of(view.rendered.gray));
  const std::vector<MarkerDetection> b = MarkerDetector(two).detect(view_of(view.rendered.gray));
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GE(a.size(), 6u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].id, b[i].id);
    EXPECT_EQ(a[i].hamming, b[i].hamming);
    EXPECT_EQ(a[i].margin, b[i].margin);
    for (int k = 0; k < 4; ++k) EXPECT_EQ(a[i].corners_px[k], b[i].corners_px[k]);
  }
}

TEST(MarkerDetectorRendered, DecimationKeepsCornerAccuracyOnLargeMarkers) {
  MarkerViewSpec spec = four_markers();
  spec.markers_per_image = 2;
  spec.min_side_px = 60;
  spec.max_side_px = 120;
  MarkerDetectorOptions options;
  options.decimation = 2;
  expect_score("decimation 2, 60-120 px", score_views(spec, kViews, 1101, options), 1.0, 0.04);
}

}  // namespace
}  // namespace waymark
