#include <waymark/localize/pose_noise.h>

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <waymark/core/error.h>

namespace waymark {
namespace {

// A target accelerating and turning, measured with known per-axis noise in the target frame.
Rigid3 measured_at(double t, std::mt19937& rng, const Eigen::Vector3d& noise_m,
                   const Eigen::Vector3d& noise_rad) {
  std::normal_distribution<double> n(0, 1);
  const Rigid3 truth = Rigid3::from_rpy_deg({180, 20 * std::sin(3 * t), 40 * t},
                                            Eigen::Vector3d(0.2 * t * t, 0.1, 3.0 - 1.0 * t));
  const Eigen::Vector3d dt(n(rng) * noise_m(0), n(rng) * noise_m(1), n(rng) * noise_m(2));
  const Eigen::Vector3d dr(n(rng) * noise_rad(0), n(rng) * noise_rad(1), n(rng) * noise_rad(2));
  // Translation noise along the camera axes, rotation noise in the target frame.
  return Rigid3(truth.rotation(), truth.translation_m() + dt) *
         Rigid3::from_rvec_tvec(dr, Eigen::Vector3d::Zero());
}

TEST(PoseNoiseEstimator, RecoversPerAxisNoiseOfAMovingTarget) {
  std::mt19937 rng(51);
  const Eigen::Vector3d noise_m(0.001, 0.002, 0.008);
  const Eigen::Vector3d noise_rad(0.004, 0.003, 0.0005);
  PoseNoiseEstimator estimator(200);
  // Irregular frame times (a dropped frame every so often) must not matter.
  double t = 0;
  for (int i = 0; i < 203; ++i) {
    EXPECT_EQ(estimator.estimate().has_value(), i >= 3 + PoseNoiseEstimator::kMinResiduals);
    estimator.add(measured_at(t, rng, noise_m, noise_rad), t);
    t += (i % 7 == 3) ? 2 / 30.0 : 1 / 30.0;
  }
  const PoseNoise estimate = *estimator.estimate();
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(estimate.translation_m(a), noise_m(a), 0.2 * noise_m(a)) << "axis " << a;
    EXPECT_NEAR(estimate.rotation_rad(a), noise_rad(a), 0.2 * noise_rad(a)) << "axis " << a;
  }
}

TEST(PoseNoiseEstimator, IgnoresAFewGlitchesAndRunBreaks) {
  std::mt19937 rng(52);
  const Eigen::Vector3d noise_m = Eigen::Vector3d::Constant(0.002);
  const Eigen::Vector3d noise_rad = Eigen::Vector3d::Constant(0.002);
  PoseNoiseEstimator estimator(60);
  for (int i = 0; i < 63; ++i) {
    Rigid3 measured = measured_at(i / 30.0, rng, noise_m, noise_rad);
    // A frame 30 cm off spoils four residuals: a plain RMS would come out ~15x high.
    if (i == 30) {
      measured = Rigid3(measured.rotation(), measured.translation_m().array() + 0.3);
    }
    if (i == 50) estimator.break_run();  // e.g. the board lost for a frame
    estimator.add(measured, i / 30.0);
  }
  const PoseNoise estimate = *estimator.estimate();
  EXPECT_NEAR(estimate.translation_m.norm(), noise_m.norm(), 0.3 * noise_m.norm());
  EXPECT_NEAR(estimate.rotation_rad.norm(), noise_rad.norm(), 0.3 * noise_rad.norm());
  estimator.clear();
  EXPECT_FALSE(estimator.estimate().has_value());
}

TEST(PoseNoiseEstimator, RejectsATooShortWindow) {
  EXPECT_THROW(PoseNoiseEstimator(PoseNoiseEstimator::kMinResiduals - 1), InvalidArgument);
}

}  // namespace
}  // namespace waymark
