// Sensor noise: its estimate follows the truth, the smoothing it triggers stops noise from
// flooding the segmentation, and noisy rendered markers are found with clean-image accuracy and
// nothing reported where there is none.
#include <waymark/detect/marker_detector.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <waymark/detect/internal/noise.h>
#include <waymark/detect/internal/threshold.h>
#include <waymark/detect/rendered_markers_test.h>
#include <waymark/sim/marker_views.h>

namespace waymark {
namespace {

// A scene with structure: a horizontal ramp, a dark square and thin stripes, plus white noise.
cv::Mat structured(double noise_sigma_grey, std::uint64_t seed) {
  cv::Mat scene(480, 640, CV_64FC1);
  for (int y = 0; y < scene.rows; ++y) {
    for (int x = 0; x < scene.cols; ++x) scene.at<double>(y, x) = 60 + 0.2 * x;
  }
  cv::rectangle(scene, cv::Rect(100, 100, 120, 120), cv::Scalar(20), cv::FILLED);
  for (int x = 400; x < 600; x += 8) {
    cv::rectangle(scene, cv::Rect(x, 300, 4, 150), cv::Scalar(230), cv::FILLED);
  }
  if (noise_sigma_grey > 0) {
    cv::Mat noise(scene.size(), CV_64FC1);
    cv::RNG rng(seed);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, noise_sigma_grey);
    scene += noise;
  }
  cv::Mat gray;
  scene.convertTo(gray, CV_8UC1);
  return gray;
}

TEST(MarkerDetectorNoise, EstimateFollowsTheTrueNoiseDespiteEdges) {
  EXPECT_LT(internal::estimate_noise_grey(structured(0, 1)), 0.5);
  for (const double sigma : {2.0, 5.0, 10.0, 15.0, 25.0}) {
    const double estimate = internal::estimate_noise_grey(structured(sigma, 11));
    EXPECT_NEAR(estimate, sigma, 0.12 * sigma + 0.3) << "true sigma " << sigma;
  }
  EXPECT_EQ(internal::estimate_noise_grey(cv::Mat(2, 2, CV_8UC1, cv::Scalar(7))), 0);
}

TEST(MarkerDetectorNoise, SmoothingOnlyAboveAFifthOfTheContrastAndGrowsWithNoise) {
  EXPECT_EQ(internal::search_smoothing_sigma_px(1.5, 20), 0);
  EXPECT_EQ(internal::search_smoothing_sigma_px(3.9, 20), 0);
  EXPECT_GT(internal::search_smoothing_sigma_px(4.1, 20), 0);
  const double at_10 = internal::search_smoothing_sigma_px(10, 20);
  const double at_15 = internal::search_smoothing_sigma_px(15, 20);
  EXPECT_GT(at_10, 0.5);
  EXPECT_GT(at_15, at_10);
  EXPECT_LE(internal::search_smoothing_sigma_px(200, 20), 3.0);
  // A higher contrast floor tolerates more noise unsmoothed.
  EXPECT_EQ(internal::search_smoothing_sigma_px(10, 60), 0);
}

// The cost of noise is the threshold marking half of all pixels as "dark near an edge", every
// speck a contour to trace; the smoothing chosen for the estimated noise must leave almost none.
TEST(MarkerDetectorNoise, SmoothingLeavesTheThresholdQuietOnPureNoise) {
  cv::RNG rng(31);
  for (const double sigma : {6.0, 10.0, 15.0, 25.0}) {
    cv::Mat noise(480, 640, CV_64FC1);
    rng.fill(noise, cv::RNG::NORMAL, 128.0, sigma);
    cv::Mat gray;
    noise.convertTo(gray, CV_8UC1);
    const double sigma_px =
        internal::search_smoothing_sigma_px(internal::estimate_noise_grey(gray), 20);
    ASSERT_GT(sigma_px, 0) << "noise " << sigma;
    cv::Mat smoothed;
    cv::GaussianBlur(gray, smoothed, cv::Size(), sigma_px, sigma_px, cv::BORDER_REPLICATE);
    const double pixels = static_cast<double>(gray.total());
    EXPECT_GT(cv::countNonZero(internal::dark_mask(gray, 20)), 0.3 * pixels) << "noise " << sigma;
    EXPECT_LT(cv::countNonZero(internal::dark_mask(smoothed, 20)), 0.005 * pixels)
        << "noise " << sigma << ", smoothing sigma " << sigma_px << " px";
  }
}

using test::Score;
using test::score_views;

void expect_found(double noise_sigma_grey, std::uint64_t seed, double min_recall,
                  double max_rmse_px) {
  MarkerViewSpec spec;
  spec.markers_per_image = 4;
  spec.background = MarkerViewSpec::BackgroundKind::kTexture;
  spec.stressors.noise_sigma_grey = noise_sigma_grey;
  const Score score = score_views(spec, 8, seed);
  SCOPED_TRACE("noise sigma " + std::to_string(noise_sigma_grey));
  EXPECT_GE(score.found, min_recall * score.markers) << score.found << " of " << score.markers;
  ASSERT_GT(score.corners, 0);
  EXPECT_LE(score.rmse_px(), max_rmse_px);
  EXPECT_EQ(score.false_positives, 0);
  EXPECT_EQ(score.off_by_more_than_1px, 0);
}

TEST(MarkerDetectorNoise, NoisyRenderedMarkersAreFoundAccurately) {
  expect_found(10, 1301, 0.95, 0.15);
  expect_found(15, 1401, 0.9, 0.2);
}

// Below the noise limit the searched image is not touched: results equal those with adaptation off.
TEST(MarkerDetectorNoise, LowNoiseViewsAreSearchedUnchanged) {
  MarkerViewSpec spec;
  spec.markers_per_image = 4;
  spec.min_side_px = 12;
  spec.max_side_px = 40;
  spec.stressors.noise_sigma_grey = 2;
  MarkerDetectorOptions off;
  off.adapt_to_noise = false;
  const MarkerDetector adapting{MarkerDetectorOptions{}};
  const MarkerDetector plain(off);
  for (std::uint64_t seed = 1601; seed < 1604; ++seed) {
    const MarkerView view = random_marker_view(spec, seed);
    const std::vector<MarkerDetection> a = adapting.detect(view_of(view.rendered.gray));
    const std::vector<MarkerDetection> b = plain.detect(view_of(view.rendered.gray));
    ASSERT_EQ(a.size(), b.size());
    EXPECT_GE(a.size(), 3u);
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].id, b[i].id);
      for (int k = 0; k < 4; ++k) EXPECT_EQ(a[i].corners_px[k], b[i].corners_px[k]);
    }
  }
}

TEST(MarkerDetectorNoise, NothingOnPureNoise) {
  MarkerDetectorOptions options;
  options.families = {"apriltag_36h11", "aruco_6x6_250", "apriltag_41h12", "aruco_4x4_50"};
  const MarkerDetector detector(options);
  cv::RNG rng(1501);
  for (const double sigma : {6.0, 10.0, 15.0, 25.0}) {
    for (const double mean : {60.0, 128.0, 190.0}) {
      cv::Mat noise(480, 640, CV_64FC1);
      rng.fill(noise, cv::RNG::NORMAL, mean, sigma);
      cv::Mat gray;
      noise.convertTo(gray, CV_8UC1);
      EXPECT_TRUE(detector.detect(view_of(gray)).empty()) << "sigma " << sigma << " mean " << mean;
    }
  }
}

}  // namespace
}  // namespace waymark
