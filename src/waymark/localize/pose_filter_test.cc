#include <waymark/localize/pose_filter.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include <waymark/core/error.h>

namespace waymark {
namespace {

constexpr double kFps = 30.0;
// Frames left out of the error statistics while the noise estimate and the filter settle.
constexpr int kSettleFrames = 30;

Eigen::Vector3d rotation_vector(const Eigen::Quaterniond& q) {
  return Rigid3(q, Eigen::Vector3d::Zero()).rvec();
}

// The true pose and its velocities (translation in the camera frame; angular velocity in the
// camera frame too), so that errors can be split along the direction of motion.
struct Truth {
  Rigid3 pose;
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity_radps = Eigen::Vector3d::Zero();
};
using Trajectory = std::function<Truth(double)>;

struct Errors {
  double raw_rms_m = 0;
  double filtered_rms_m = 0;
  double raw_rms_rad = 0;
  double filtered_rms_rad = 0;
  // Mean filtered error along the direction of motion, over the frames in motion: negative
  // means behind the truth (lag).
  double along_motion_m = 0;
  double along_turn_rad = 0;
};

// Runs the filter over `runs` noisy copies of a trajectory (seeds seed, seed+1, ...) with
// Gaussian noise applied in the target frame, measured = truth * exp(noise), and returns the
// errors against the truth after the settling frames.
Errors run(const Trajectory& truth_at, int frames, unsigned seed, double noise_m, double noise_rad,
           int runs = 1) {
  Errors e;
  int counted = 0;
  int moving = 0;
  int turning = 0;
  for (int r = 0; r < runs; ++r) {
    PoseFilter filter;
    std::mt19937 rng(seed + static_cast<unsigned>(r));
    std::normal_distribution<double> n(0, 1);
    for (int i = 0; i < frames; ++i) {
      const double t = i / kFps;
      const Truth truth = truth_at(t);
      const Rigid3 noise =
          Rigid3::from_rvec_tvec(Eigen::Vector3d(n(rng), n(rng), n(rng)) * noise_rad,
                                 Eigen::Vector3d(n(rng), n(rng), n(rng)) * noise_m);
      const Rigid3 measured = truth.pose * noise;
      const Rigid3 filtered = filter.update(measured, t);
      if (i < kSettleFrames) continue;
      ++counted;
      const Eigen::Vector3d error_m = filtered.translation_m() - truth.pose.translation_m();
      e.raw_rms_m += (measured.translation_m() - truth.pose.translation_m()).squaredNorm();
      e.filtered_rms_m += error_m.squaredNorm();
      e.raw_rms_rad += std::pow(rotation_angle_between_rad(measured, truth.pose), 2);
      e.filtered_rms_rad += std::pow(rotation_angle_between_rad(filtered, truth.pose), 2);
      if (truth.velocity_mps.norm() > 0.05) {
        e.along_motion_m += error_m.dot(truth.velocity_mps.normalized());
        ++moving;
      }
      if (truth.angular_velocity_radps.norm() > 0.05) {
        const Eigen::Vector3d error_rad =
            rotation_vector(filtered.rotation() * truth.pose.rotation().conjugate());
        e.along_turn_rad += error_rad.dot(truth.angular_velocity_radps.normalized());
        ++turning;
      }
    }
  }
  e.raw_rms_m = std::sqrt(e.raw_rms_m / counted);
  e.filtered_rms_m = std::sqrt(e.filtered_rms_m / counted);
  e.raw_rms_rad = std::sqrt(e.raw_rms_rad / counted);
  e.filtered_rms_rad = std::sqrt(e.filtered_rms_rad / counted);
  if (moving > 0) e.along_motion_m /= moving;
  if (turning > 0) e.along_turn_rad /= turning;
  return e;
}

// A kart closing in on the board at 1 m/s while turning at 0.5 rad/s for 1.5 s, then braking
// at 2 m/s^2 and 1 rad/s^2 to a stop, then standing. The board faces the camera (turned 180
// degrees about x) and the turn is about the camera's y axis (vertical).
Truth braking_kart(double t) {
  constexpr double kCruiseS = 1.5;
  constexpr double kSpeedMps = 1.0;
  constexpr double kTurnRadps = 0.5;
  constexpr double kBrakeS = 0.5;
  const double cruise = std::min(t, kCruiseS);
  const double brake = std::clamp(t - kCruiseS, 0.0, kBrakeS);
  const double distance_m = kSpeedMps * (cruise + brake - brake * brake / (2 * kBrakeS));
  const double angle_rad = kTurnRadps * (cruise + brake - brake * brake / (2 * kBrakeS));
  const double slow_down = t < kCruiseS ? 1.0 : std::max(0.0, 1 - (t - kCruiseS) / kBrakeS);
  Truth truth;
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(angle_rad, Eigen::Vector3d::UnitY()));
  const Eigen::Quaterniond facing(Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()));
  truth.pose = Rigid3(turn * facing, Eigen::Vector3d(0.1, 0.05, 3.0 - distance_m));
  truth.velocity_mps = Eigen::Vector3d(0, 0, -kSpeedMps * slow_down);
  truth.angular_velocity_radps = Eigen::Vector3d(0, kTurnRadps * slow_down, 0);
  return truth;
}

// The demo's motion: closing from 3 m while weaving (0.6 Hz, 25 degrees of yaw, up to 6
// rad/s^2) and pitching.
Truth weaving_kart(double t) {
  const double weave = std::sin(2 * std::numbers::pi * 0.6 * t);
  const double distance_m = 3.0 - 0.8 * t;
  Truth truth;
  truth.pose = Rigid3::from_rpy_deg({180.0 + 8.0 * std::sin(3.1 * t), 25.0 * weave, 0},
                                    Eigen::Vector3d(0.25 * weave, 0.05, distance_m));
  return truth;
}

TEST(PoseFilter, StillTargetJitterIsStronglyReduced) {
  const Rigid3 still = Rigid3::from_rpy_deg({180, 10, 5}, Eigen::Vector3d(0.1, 0, 1.5));
  const Errors e = run([&](double) { return Truth{still}; }, 300, 41, 0.003, 0.004);
  EXPECT_LT(e.filtered_rms_m, 0.4 * e.raw_rms_m);
  EXPECT_LT(e.filtered_rms_rad, 0.4 * e.raw_rms_rad);
}

TEST(PoseFilter, FollowsRealMotionWithoutLag) {
  // An unadaptive low-pass steady enough for the still target would lag by many centimetres
  // here; the filter must reduce the noise and stay unbiased along the motion.
  constexpr double kNoiseM = 0.003;
  constexpr double kNoiseRad = 0.004;
  const Errors e = run(braking_kart, 90, 42, kNoiseM, kNoiseRad, 20);
  EXPECT_LT(e.filtered_rms_m, e.raw_rms_m);
  EXPECT_LT(e.filtered_rms_rad, e.raw_rms_rad);
  EXPECT_LT(std::abs(e.along_motion_m), kNoiseM / 3);
  EXPECT_LT(std::abs(e.along_turn_rad), kNoiseRad / 3);
}

TEST(PoseFilter, AddsNoLagWhenThereIsNothingToSmooth) {
  for (const Trajectory& trajectory : {Trajectory(braking_kart), Trajectory(weaving_kart)}) {
    const Errors e = run(trajectory, 90, 43, 1e-5, 1e-5);
    EXPECT_LT(e.filtered_rms_m, 3 * e.raw_rms_m);
    EXPECT_LT(e.filtered_rms_rad, 3 * e.raw_rms_rad);
  }
}

TEST(PoseFilter, UsesTheNoiseTheCallerGives) {
  // With the noise given, smoothing starts at the second frame.
  PoseFilter filter;
  std::mt19937 rng(44);
  std::normal_distribution<double> n(0, 0.003);
  const Rigid3 still = Rigid3::from_rpy_deg({180, 0, 0}, Eigen::Vector3d(0, 0, 1.0));
  PoseNoise noise;
  noise.translation_m = Eigen::Vector3d::Constant(0.003);
  noise.rotation_rad = Eigen::Vector3d::Constant(0.001);
  double raw = 0;
  double filtered = 0;
  for (int i = 0; i < 10; ++i) {
    const Rigid3 measured(still.rotation(),
                          still.translation_m() + Eigen::Vector3d(n(rng), n(rng), n(rng)));
    const Rigid3 out = filter.update(measured, i / kFps, noise);
    if (i == 0) continue;
    raw += (measured.translation_m() - still.translation_m()).squaredNorm();
    filtered += (out.translation_m() - still.translation_m()).squaredNorm();
  }
  EXPECT_LT(filtered, 0.5 * raw);
  noise.rotation_rad.x() = -1;
  EXPECT_THROW(filter.update(still, 1.0, noise), InvalidArgument);
}

// Feeds a still target with noise for a second, so that the filter smooths hard.
void settle(PoseFilter& filter, const Rigid3& pose, std::mt19937& rng, double& t) {
  std::normal_distribution<double> n(0, 0.003);
  for (int i = 0; i < 30; ++i, t += 1 / kFps) {
    filter.update(
        Rigid3(pose.rotation(), pose.translation_m() + Eigen::Vector3d(n(rng), n(rng), n(rng))), t);
  }
}

TEST(PoseFilter, ResetAndGapsStartAfresh) {
  std::mt19937 rng(45);
  PoseFilter filter;
  const Rigid3 a = Rigid3::from_rpy_deg({180, 0, 0}, Eigen::Vector3d(0, 0, 1.0));
  const Rigid3 b = Rigid3::from_rpy_deg({180, 20, 0}, Eigen::Vector3d(0.01, 0, 1.01));
  double t = 0;
  settle(filter, a, rng, t);
  EXPECT_TRUE(filter.has_history());
  filter.reset();
  EXPECT_FALSE(filter.has_history());
  // After a reset the first measurement is returned as it is: no stale history leaks in,
  // even for a pose close enough to have been smoothed in.
  Rigid3 out = filter.update(b, t);
  EXPECT_LT((out.translation_m() - b.translation_m()).norm(), 1e-12);
  EXPECT_LT(rotation_angle_between_rad(out, b), 1e-12);
  // The same after a gap longer than max_gap_s and after time going backwards.
  settle(filter, a, rng, t);
  out = filter.update(b, t + 0.6);
  EXPECT_LT((out.translation_m() - b.translation_m()).norm(), 1e-12);
  settle(filter, a, rng, t);
  out = filter.update(b, 0.5);
  EXPECT_LT((out.translation_m() - b.translation_m()).norm(), 1e-12);
}

TEST(PoseFilter, JumpRestartsAtOnce) {
  std::mt19937 rng(46);
  PoseFilter filter;
  const Rigid3 a = Rigid3::from_rpy_deg({180, 0, 0}, Eigen::Vector3d(0, 0, 1.0));
  double t = 0;
  settle(filter, a, rng, t);
  // A 0.5 m jump (another target) is taken at once, not smoothed in.
  const Rigid3 moved = Rigid3::from_rpy_deg({180, 0, 0}, Eigen::Vector3d(0.5, 0, 1.0));
  Rigid3 out = filter.update(moved, t);
  EXPECT_LT((out.translation_m() - moved.translation_m()).norm(), 1e-12);
  // So is a pose flip: the same place, the board seen tilted the other way.
  settle(filter, a, rng, t);
  const Rigid3 flipped = Rigid3::from_rpy_deg({180, 30, 0}, a.translation_m());
  out = filter.update(flipped, t);
  EXPECT_LT(rotation_angle_between_rad(out, flipped), 1e-12);
}

TEST(PoseFilter, ValidatesOptions) {
  const auto rejects = [](const std::function<void(PoseFilterOptions&)>& change) {
    PoseFilterOptions options;
    change(options);
    EXPECT_THROW(options.validate(), InvalidArgument);
    EXPECT_THROW(PoseFilter{options}, InvalidArgument);
  };
  EXPECT_NO_THROW(PoseFilterOptions().validate());
  rejects([](PoseFilterOptions& o) { o.steady_acceleration_mps2 = 0; });
  rejects([](PoseFilterOptions& o) { o.manoeuvre_angular_acceleration_radps2 = NAN; });
  rejects([](PoseFilterOptions& o) { o.steady_acceleration_mps2 = 5; });
  rejects([](PoseFilterOptions& o) { o.max_gap_s = -1; });
  rejects([](PoseFilterOptions& o) { o.noise_window_frames = 3; });
}

}  // namespace
}  // namespace waymark
