#include <waymark/calib/calibration.h>

#include <random>

#include <gtest/gtest.h>

#include <waymark/calib/calibration_error.h>
#include <waymark/calib/synthetic_views_test.h>
#include <waymark/core/error.h>

namespace waymark {
namespace {

struct Problem {
  Camera truth = test::truth_camera();
  Checkerboard board{{9, 6}, 0.03};
  std::vector<CalibrationView> views;
};

Problem noisy_problem(std::uint64_t seed, int view_count) {
  Problem problem;
  std::mt19937_64 rng(seed);
  const std::vector<Rigid3> poses =
      test::varied_poses(problem.truth, problem.board, view_count, rng);
  problem.views = test::noisy_views(problem.truth, problem.board, poses, 0.2, rng);
  return problem;
}

// A view whose corners are 4 px off (as a misdetection or a board that moved gives) is dropped,
// named with a reason, and the fit without it recovers the camera.
TEST(Calibration, DropsAnOutlierViewAndFitsAgainWithoutIt) {
  Problem problem = noisy_problem(42, 12);
  std::mt19937_64 rng(43);
  std::normal_distribution<double> gross(0, 4.0);
  for (Eigen::Vector2d& p : problem.views[5].corners_px)
    p += Eigen::Vector2d(gross(rng), gross(rng));
  const CalibrationResult result = calibrate(problem.views, 1280, 720);
  ASSERT_EQ(result.rejected.size(), 1u);
  EXPECT_EQ(result.rejected[0].view_index, 5);
  EXPECT_EQ(result.rejected[0].source, "view5");
  EXPECT_NE(result.rejected[0].reason.find("median"), std::string::npos);
  EXPECT_GT(result.rejected[0].rms_px, 1.0);
  EXPECT_EQ(result.views_given, 12);
  ASSERT_EQ(result.fit.views.size(), 11u);
  for (const ViewFit& view : result.fit.views) EXPECT_NE(view.view_index, 5);
  EXPECT_LT(result.fit.rms_px, 0.35);
  EXPECT_NEAR(result.fit.camera.fx_px(), problem.truth.fx_px(), 0.005 * problem.truth.fx_px());
}

TEST(Calibration, KeepsEveryViewWhenRejectionIsOff) {
  Problem problem = noisy_problem(42, 12);
  for (Eigen::Vector2d& p : problem.views[5].corners_px) p.x() += (p.y() > 360 ? 3 : -3);
  CalibrationOptions options;
  options.outliers.enabled = false;
  const CalibrationResult result = calibrate(problem.views, 1280, 720, options);
  EXPECT_TRUE(result.rejected.empty());
  EXPECT_EQ(result.fit.views.size(), 12u);
}

TEST(Calibration, ConsistentViewsLoseNothing) {
  const Problem problem = noisy_problem(7, 10);
  const CalibrationResult result = calibrate(problem.views, 1280, 720);
  EXPECT_TRUE(result.rejected.empty());
  EXPECT_EQ(result.fit.views.size(), 10u);
}

TEST(Calibration, FewerViewsThanNeededIsACalibrationError) {
  const Problem problem = noisy_problem(8, 2);
  try {
    calibrate(problem.views, 1280, 720);
    FAIL() << "expected CalibrationError";
  } catch (const CalibrationError& e) {
    EXPECT_NE(std::string(e.what()).find("at least 3 views"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("got 2"), std::string::npos) << e.what();
  }
}

TEST(Calibration, InvalidOptionsAreRefused) {
  const Problem problem = noisy_problem(9, 4);
  CalibrationOptions options;
  options.min_views = 2;
  EXPECT_THROW(calibrate(problem.views, 1280, 720, options), InvalidArgument);
  options = {};
  options.outliers.median_factor = 0.5;
  EXPECT_THROW(calibrate(problem.views, 1280, 720, options), InvalidArgument);
  EXPECT_THROW(calibrate(problem.views, 0, 720), InvalidArgument);
}

// The rule itself: above both the median factor and the floor.
TEST(OutlierRejection, NeedsBothTheMedianFactorAndTheFloor) {
  CameraFit fit;
  for (const double rms : {0.1, 0.12, 0.11, 0.5, 0.13}) {
    fit.views.push_back({static_cast<int>(fit.views.size()), "v", rms, Rigid3()});
  }
  // 0.5 px is 4 x the median but under the 1 px floor.
  EXPECT_TRUE(find_outlier_views(fit, {}).empty());
  OutlierRejectionOptions strict;
  strict.min_rms_px = 0.2;
  const std::vector<RejectedView> rejected = find_outlier_views(fit, strict);
  ASSERT_EQ(rejected.size(), 1u);
  EXPECT_EQ(rejected[0].view_index, 3);
  fit.views[4].rms_px = 2.0;
  fit.views[3].rms_px = 3.0;
  // Median of {0.1, 0.12, 0.11, 3, 2} is 0.12: both go, worst first.
  const std::vector<RejectedView> two = find_outlier_views(fit, strict);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[0].view_index, 3);
  EXPECT_EQ(two[1].view_index, 4);
}

}  // namespace
}  // namespace waymark
