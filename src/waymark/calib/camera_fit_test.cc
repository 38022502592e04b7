#include <waymark/calib/camera_fit.h>

#include <cmath>
#include <iostream>
#include <random>

#include <gtest/gtest.h>

#include <waymark/calib/calibration_error.h>
#include <waymark/calib/synthetic_views_test.h>
#include <waymark/core/error.h>

namespace waymark {
namespace {

constexpr double kNoisePx = 0.2;
constexpr int kViews = 20;

Checkerboard board_9x6() { return Checkerboard({9, 6}, 0.03); }

CameraFit fit_seeded(std::uint64_t seed, DistortionModel model = DistortionModel::kK1K2P1P2K3,
                     int view_count = kViews) {
  const Camera truth = test::truth_camera();
  const Checkerboard board = board_9x6();
  std::mt19937_64 rng(seed);
  const std::vector<Rigid3> poses = test::varied_poses(truth, board, view_count, rng);
  const std::vector<CalibrationView> views = test::noisy_views(truth, board, poses, kNoisePx, rng);
  return fit_camera(views, {}, truth.width_px(), truth.height_px(), model);
}

TEST(CameraFit, RecoversTheTrueCameraFromNoisyCorners) {
  const Camera truth = test::truth_camera();
  for (const std::uint64_t seed : {20261214u, 1u, 2u}) {
    const CameraFit fit = fit_seeded(seed);
    const Camera& c = fit.camera;
    EXPECT_NEAR(c.fx_px(), truth.fx_px(), 0.003 * truth.fx_px()) << seed;
    EXPECT_NEAR(c.fy_px(), truth.fy_px(), 0.003 * truth.fy_px()) << seed;
    EXPECT_NEAR(c.cx_px(), truth.cx_px(), 0.003 * truth.cx_px()) << seed;
    EXPECT_NEAR(c.cy_px(), truth.cy_px(), 0.003 * truth.cy_px()) << seed;
    EXPECT_NEAR(c.distortion().k1, truth.distortion().k1, 0.01) << seed;
    // Isotropic noise of sigma per coordinate gives a point RMS of sigma * sqrt(2), a little
    // less after the fit absorbs some of it.
    EXPECT_GT(fit.rms_px, 0.8 * kNoisePx * std::sqrt(2.0)) << seed;
    EXPECT_LT(fit.rms_px, 1.1 * kNoisePx * std::sqrt(2.0)) << seed;
    EXPECT_EQ(fit.views.size(), static_cast<std::size_t>(kViews));
    std::cout << "seed " << seed << ": fx " << c.fx_px() << " fy " << c.fy_px() << " cx "
              << c.cx_px() << " cy " << c.cy_px() << " k1 " << c.distortion().k1 << " (sigma fx "
              << fit.std_dev.fx_px << " cx " << fit.std_dev.cx_px << " k1 "
              << fit.std_dev.distortion.k1 << ") rms " << fit.rms_px << "\n";
  }
}

// The per-view RMS and poses agree with our own projection through the fitted camera.
TEST(CameraFit, PerViewErrorsAndPosesMatchAnIndependentReprojection) {
  const Camera truth = test::truth_camera();
  const Checkerboard board = board_9x6();
  std::mt19937_64 rng(77);
  const std::vector<Rigid3> poses = test::varied_poses(truth, board, 8, rng);
  const std::vector<CalibrationView> views = test::noisy_views(truth, board, poses, kNoisePx, rng);
  const CameraFit fit =
      fit_camera(views, {1, 2, 4, 5, 6, 7}, 1280, 720, DistortionModel::kK1K2P1P2K3);
  ASSERT_EQ(fit.views.size(), 6u);
  double total = 0;
  for (const ViewFit& view : fit.views) {
    const std::vector<Eigen::Vector2d> projected =
        test::project_all(fit.camera, view.camera_from_board, board);
    double sum = 0;
    for (std::size_t k = 0; k < projected.size(); ++k) {
      sum += (projected[k] - views[view.view_index].corners_px[k]).squaredNorm();
    }
    total += sum;
    EXPECT_NEAR(view.rms_px, std::sqrt(sum / projected.size()), 1e-3) << view.source;
    EXPECT_EQ(view.source, views[view.view_index].source);
    // The pose is close to the true one: within a few millimetres.
    EXPECT_LT(
        (view.camera_from_board.translation_m() - poses[view.view_index].translation_m()).norm(),
        0.005);
  }
  EXPECT_EQ(fit.views[0].view_index, 1);
  EXPECT_EQ(fit.views[2].view_index, 4);
  EXPECT_NEAR(fit.rms_px, std::sqrt(total / (6 * board.grid().corner_count())), 1e-3);
}

// Over many seeded runs the truth lies within 3 reported standard deviations in at least 95 %
// of them, and the reported deviation is close to the spread actually seen across runs (so it
// is neither overconfident nor uselessly wide). Runs of 8 views keep the test fast (OpenCV's
// solver costs the cube of the parameter count); the deviations' honesty does not depend on it.
TEST(CameraFit, StandardDeviationsAreHonest) {
  constexpr int kRuns = 40;
  constexpr int kRunViews = 8;
  const Camera truth = test::truth_camera();
  const double true_values[] = {truth.fx_px(), truth.fy_px(),         truth.cx_px(),
                                truth.cy_px(), truth.distortion().k1, truth.distortion().k2};
  const char* names[] = {"fx", "fy", "cx", "cy", "k1", "k2"};
  int within[6] = {};
  double sum_error_sq[6] = {}, sum_sigma_sq[6] = {};
  for (int run = 0; run < kRuns; ++run) {
    const CameraFit fit = fit_seeded(1000 + run, DistortionModel::kK1K2P1P2K3, kRunViews);
    const Camera& c = fit.camera;
    const IntrinsicsStdDev& s = fit.std_dev;
    const double values[] = {c.fx_px(), c.fy_px(),         c.cx_px(),
                             c.cy_px(), c.distortion().k1, c.distortion().k2};
    const double sigmas[] = {s.fx_px, s.fy_px, s.cx_px, s.cy_px, s.distortion.k1, s.distortion.k2};
    for (int i = 0; i < 6; ++i) {
      ASSERT_GT(sigmas[i], 0) << names[i];
      const double error = values[i] - true_values[i];
      if (std::abs(error) <= 3 * sigmas[i]) ++within[i];
      sum_error_sq[i] += error * error;
      sum_sigma_sq[i] += sigmas[i] * sigmas[i];
    }
  }
  for (int i = 0; i < 6; ++i) {
    EXPECT_GE(within[i], 0.95 * kRuns) << names[i];
    std::cout << names[i] << ": truth within 3 sigma in " << within[i] << "/" << kRuns
              << " runs; rms error / rms reported sigma = "
              << std::sqrt(sum_error_sq[i] / sum_sigma_sq[i]) << "\n";
    // With 40 runs the spread is known to about +-11 % (1 sigma); OpenCV 4.6's own deviations
    // are sqrt(2) too wide (ratio 0.71), which this catches.
    const double ratio = std::sqrt(sum_error_sq[i] / sum_sigma_sq[i]);
    EXPECT_GT(ratio, 0.78) << names[i] << " deviations are reported too wide";
    EXPECT_LT(ratio, 1.3) << names[i] << " deviations are reported too narrow";
  }
}

TEST(CameraFit, ModelK1K2HoldsTheOtherCoefficientsAtZero) {
  const CameraFit fit = fit_seeded(5, DistortionModel::kK1K2);
  const Distortion& d = fit.camera.distortion();
  EXPECT_EQ(d.p1, 0);
  EXPECT_EQ(d.p2, 0);
  EXPECT_EQ(d.k3, 0);
  EXPECT_EQ(fit.std_dev.distortion.p1, 0);
  EXPECT_EQ(fit.std_dev.distortion.k3, 0);
  EXPECT_GT(fit.std_dev.distortion.k2, 0);
  EXPECT_NEAR(d.k1, -0.25, 0.01);
  EXPECT_NEAR(d.k2, 0.08, 0.02);
  EXPECT_EQ(fit.model, DistortionModel::kK1K2);
}

TEST(CameraFit, RationalModelEstimatesK4ToK6) {
  const CameraFit fit = fit_seeded(6, DistortionModel::kRational);
  EXPECT_GT(fit.std_dev.distortion.k4, 0);
  EXPECT_GT(fit.std_dev.distortion.k6, 0);
  EXPECT_NEAR(fit.camera.fx_px(), 1000.0, 0.01 * 1000.0);
}

TEST(CameraFit, RejectsAViewWithTheWrongCornerCount) {
  const Checkerboard board = board_9x6();
  std::vector<CalibrationView> views(3);
  for (CalibrationView& view : views) {
    view.corners_px.assign(54, Eigen::Vector2d(1, 1));
    view.corners_in_board_m = board.corners_in_board();
  }
  views[1].source = "short.png";
  views[1].corners_px.resize(40);
  try {
    fit_camera(views, {}, 640, 480, DistortionModel::kK1K2);
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("short.png"), std::string::npos) << e.what();
  }
}

TEST(DistortionModel, ParsesTheCommandLineNames) {
  EXPECT_EQ(parse_distortion_model("k1k2"), DistortionModel::kK1K2);
  EXPECT_EQ(parse_distortion_model("k1k2p1p2k3"), DistortionModel::kK1K2P1P2K3);
  EXPECT_EQ(parse_distortion_model("rational"), DistortionModel::kRational);
  EXPECT_EQ(to_string(DistortionModel::kRational), "rational");
  EXPECT_THROW(parse_distortion_model("fisheye"), InvalidArgument);
  EXPECT_EQ(estimated_parameter_names(DistortionModel::kK1K2).size(), 6u);
}

}  // namespace
}  // namespace waymark
