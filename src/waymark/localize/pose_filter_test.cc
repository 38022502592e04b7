#include <waymark/localize/pose_filter.h>

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include <waymark/core/error.h>

namespace waymark {
namespace {

constexpr double kFps = 30.0;

struct Errors {
  double raw_rms_m = 0;
  double filtered_rms_m = 0;
  double raw_rms_rad = 0;
  double filtered_rms_rad = 0;
};

// Runs the filter on a trajectory with Gaussian measurement noise and returns the RMS errors
// against the truth, after a settling time.
template <typename Trajectory>
Errors run(Trajectory truth_at, int frames, unsigned seed, double noise_m, double noise_rad) {
  PoseFilter filter;
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0, 1);
  Errors e;
  int counted = 0;
  for (int i = 0; i < frames; ++i) {
    const double t = i / kFps;
    const Rigid3 truth = truth_at(t);
    const Rigid3 noise = Rigid3::from_rvec_tvec(Eigen::Vector3d(n(rng), n(rng), n(rng)) * noise_rad,
                                                Eigen::Vector3d(n(rng), n(rng), n(rng)) * noise_m);
    const Rigid3 measured = truth * noise;
    const Rigid3 filtered = filter.update(measured, t);
    if (i < 15) continue;
    ++counted;
    e.raw_rms_m += (measured.translation_m() - truth.translation_m()).squaredNorm();
    e.filtered_rms_m += (filtered.translation_m() - truth.translation_m()).squaredNorm();
    e.raw_rms_rad += std::pow(rotation_angle_between_rad(measured, truth), 2);
    e.filtered_rms_rad += std::pow(rotation_angle_between_rad(filtered, truth), 2);
  }
  e.raw_rms_m = std::sqrt(e.raw_rms_m / counted);
  e.filtered_rms_m = std::sqrt(e.filtered_rms_m / counted);
  e.raw_rms_rad = std::sqrt(e.raw_rms_rad / counted);
  e.filtered_rms_rad = std::sqrt(e.filtered_rms_rad / counted);
  return e;
}

TEST(PoseFilter, StillTargetJitterIsStronglyReduced) {
  const Rigid3 still = Rigid3::from_rpy_deg({180, 10, 5}, Eigen::Vector3d(0.1, 0, 1.5));
  const Errors e = run([&](double) { return still; }, 300, 41, 0.003, 0.004);
  EXPECT_LT(e.filtered_rms_m, 0.4 * e.raw_rms_m);
  EXPECT_LT(e.filtered_rms_rad, 0.4 * e.raw_rms_rad);
}

TEST(PoseFilter, FollowsRealMotionWithoutLag) {
  // A kart closing in at 1 m/s while turning at 0.5 rad/s: an unadaptive low-pass at the rest
  // cutoff would lag by ~ v * tau = 16 cm; the filter must stay within noise levels.
  const auto moving = [](double t) {
    return Rigid3::from_rpy_deg({180, 0, 28.6 * t}, Eigen::Vector3d(0.1, 0, 3.0 - 1.0 * t));
  };
  const Errors e = run(moving, 75, 42, 0.003, 0.004);
  EXPECT_LT(e.filtered_rms_m, 1.5 * e.raw_rms_m);
  EXPECT_LT(e.filtered_rms_rad, 1.5 * e.raw_rms_rad);
}

TEST(PoseFilter, SuddenJumpIsFollowedWithinAFewFrames) {
  PoseFilter filter;
  const Rigid3 a = Rigid3::from_rpy_deg({180, 0, 0}, Eigen::Vector3d(0, 0, 1.0));
  const Rigid3 b = Rigid3::from_rpy_deg({180, 0, 0}, Eigen::Vector3d(0.3, 0, 1.0));
  int i = 0;
  for (; i < 30; ++i) filter.update(a, i / kFps);
  Rigid3 out;
  for (int k = 0; k < 6; ++k, ++i) out = filter.update(b, i / kFps);
  EXPECT_LT((out.translation_m() - b.translation_m()).norm(), 0.03);
}

TEST(PoseFilter, ResetAndGapsStartAfresh) {
  PoseFilter filter;
  const Rigid3 a = Rigid3::from_rpy_deg({180, 0, 0}, Eigen::Vector3d(0, 0, 1.0));
  const Rigid3 b = Rigid3::from_rpy_deg({180, 20, 0}, Eigen::Vector3d(0.5, 0, 2.0));
  filter.update(a, 0.0);
  filter.update(a, 1 / kFps);
  filter.reset();
  EXPECT_FALSE(filter.has_history());
  // After a reset the first measurement is returned as it is: no stale history leaks in.
  Rigid3 out = filter.update(b, 2 / kFps);
  EXPECT_LT((out.translation_m() - b.translation_m()).norm(), 1e-12);
  // The same after a gap longer than max_gap_s and after time going backwards.
  out = filter.update(a, 10.0);
  EXPECT_LT((out.translation_m() - a.translation_m()).norm(), 1e-12);
  out = filter.update(b, 1.0);
  EXPECT_LT((out.translation_m() - b.translation_m()).norm(), 1e-12);
}

TEST(PoseFilter, ValidatesOptions) {
  PoseFilterOptions options;
  options.min_cutoff_hz = 0;
  EXPECT_THROW(PoseFilter{options}, InvalidArgument);
}

}  // namespace
}  // namespace waymark
