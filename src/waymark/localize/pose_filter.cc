#include <waymark/localize/pose_filter.h>

#include <cmath>
#include <string>
#include <vector>

#include <waymark/core/error.h>

namespace waymark {
namespace {

// Noise below this (m or rad) is taken as this, so that exact synthetic measurements keep the
// Kalman filters well defined; it is far below anything a camera measures.
constexpr double kNoiseFloor = 1e-9;

Eigen::Vector3d rotation_vector(const Eigen::Quaterniond& q) {
  return Rigid3(q, Eigen::Vector3d::Zero()).rvec();
}

Eigen::Quaterniond from_rotation_vector(const Eigen::Vector3d& v) {
  return Rigid3::from_rvec_tvec(v, Eigen::Vector3d::Zero()).rotation();
}

void check_noise(const Eigen::Vector3d& sigma, const char* what) {
  for (int a = 0; a < 3; ++a) {
    if (!(sigma(a) >= 0) || !std::isfinite(sigma(a))) {
      throw InvalidArgument(std::string("pose filter: the measurement noise of the ") + what +
                            " must be finite and not negative, got " + std::to_string(sigma(a)) +
                            " on axis " + std::to_string(a));
    }
  }
}

// The steady, sustained-acceleration and manoeuvre models; the most permissive one last.
std::vector<MotionModel> motion_models(double steady, double jerk, double manoeuvre) {
  using Kind = MotionModel::Kind;
  return {{Kind::kConstantVelocity, steady},
          {Kind::kConstantAcceleration, jerk},
          {Kind::kConstantVelocity, manoeuvre}};
}

PoseNoise floored(PoseNoise noise) {
  noise.translation_m = noise.translation_m.cwiseMax(kNoiseFloor);
  noise.rotation_rad = noise.rotation_rad.cwiseMax(kNoiseFloor);
  return noise;
}

}  // namespace

void PoseFilterOptions::validate() const {
  const auto check = [](double value, const char* name) {
    if (!(value > 0) || !std::isfinite(value)) {
      throw InvalidArgument(std::string("pose filter option ") + name +
                            " must be positive and finite, got " + std::to_string(value));
    }
  };
  check(steady_acceleration_mps2, "steady_acceleration_mps2");
  check(manoeuvre_acceleration_mps2, "manoeuvre_acceleration_mps2");
  check(steady_angular_acceleration_radps2, "steady_angular_acceleration_radps2");
  check(manoeuvre_angular_acceleration_radps2, "manoeuvre_angular_acceleration_radps2");
  check(sustained_jerk_mps3, "sustained_jerk_mps3");
  check(sustained_angular_jerk_radps3, "sustained_angular_jerk_radps3");
  check(mode_switch_rate_hz, "mode_switch_rate_hz");
  check(restart_gate_sigmas, "restart_gate_sigmas");
  check(start_speed_mps, "start_speed_mps");
  check(start_angular_speed_radps, "start_angular_speed_radps");
  check(max_gap_s, "max_gap_s");
  if (!(steady_acceleration_mps2 < manoeuvre_acceleration_mps2)) {
    throw InvalidArgument(
        "pose filter option steady_acceleration_mps2 must be below manoeuvre_acceleration_mps2 "
        "(the steady model is the one that smooths), got " +
        std::to_string(steady_acceleration_mps2) + " and " +
        std::to_string(manoeuvre_acceleration_mps2));
  }
  if (!(steady_angular_acceleration_radps2 < manoeuvre_angular_acceleration_radps2)) {
    throw InvalidArgument(
        "pose filter option steady_angular_acceleration_radps2 must be below "
        "manoeuvre_angular_acceleration_radps2, got " +
        std::to_string(steady_angular_acceleration_radps2) + " and " +
        std::to_string(manoeuvre_angular_acceleration_radps2));
  }
  if (noise_window_frames < PoseNoiseEstimator::kMinResiduals) {
    throw InvalidArgument("pose filter option noise_window_frames must be at least " +
                          std::to_string(PoseNoiseEstimator::kMinResiduals) + ", got " +
                          std::to_string(noise_window_frames));
  }
}

PoseFilter::PoseFilter(PoseFilterOptions options)
    : options_((options.validate(), options)), noise_estimator_(options.noise_window_frames) {}

void PoseFilter::reset() {
  state_.reset();
  noise_estimator_.break_run();
}

Rigid3 PoseFilter::update(const Rigid3& measured, double time_s) {
  return filter(measured, time_s, std::nullopt);
}

Rigid3 PoseFilter::update(const Rigid3& measured, double time_s, const PoseNoise& noise) {
  check_noise(noise.translation_m, "translation");
  check_noise(noise.rotation_rad, "rotation");
  return filter(measured, time_s, noise);
}

Rigid3 PoseFilter::filter(const Rigid3& measured, double time_s,
                          const std::optional<PoseNoise>& given_noise) {
  if (last_time_s_ && !(time_s > *last_time_s_)) {
    // A new video: neither the motion nor the noise carries over.
    state_.reset();
    noise_estimator_.clear();
  } else if (last_time_s_ && time_s - *last_time_s_ > options_.max_gap_s) {
    state_.reset();
    noise_estimator_.break_run();
  }
  last_time_s_ = time_s;
  noise_estimator_.add(measured, time_s);

  const std::optional<PoseNoise> noise = given_noise ? given_noise : noise_estimator_.estimate();
  if (!noise) return measured;  // nothing known yet to tell noise from motion
  const PoseNoise sigma = floored(*noise);
  if (!state_) return start(measured, time_s, sigma);

  State& s = *state_;
  const double dt_s = time_s - s.time_s;
  const Eigen::Vector3d rotation_offset_rad =
      rotation_vector(s.reference.conjugate() * measured.rotation());
  const double gate = options_.restart_gate_sigmas;
  if (!s.translation.update(measured.translation_m(), sigma.translation_m, dt_s, gate) ||
      !s.rotation.update(rotation_offset_rad, sigma.rotation_rad, dt_s, gate)) {
    return start(measured, time_s, sigma);  // far beyond any motion allowed: a new target
  }
  // Re-centre the rotation on its new estimate, so that its offsets stay small.
  const Eigen::Vector3d correction_rad = s.rotation.position();
  s.reference = (s.reference * from_rotation_vector(correction_rad)).normalized();
  s.rotation.shift(correction_rad);
  s.time_s = time_s;
  return Rigid3(s.reference, s.translation.position());
}

Rigid3 PoseFilter::start(const Rigid3& measured, double time_s, const PoseNoise& noise) {
  state_.emplace(
      State{MotionImm(motion_models(options_.steady_acceleration_mps2, options_.sustained_jerk_mps3,
                                    options_.manoeuvre_acceleration_mps2),
                      options_.mode_switch_rate_hz),
            MotionImm(motion_models(options_.steady_angular_acceleration_radps2,
                                    options_.sustained_angular_jerk_radps3,
                                    options_.manoeuvre_angular_acceleration_radps2),
                      options_.mode_switch_rate_hz),
            measured.rotation(), time_s});
  state_->translation.start(measured.translation_m(), noise.translation_m,
                            options_.start_speed_mps);
  state_->rotation.start(Eigen::Vector3d::Zero(), noise.rotation_rad,
                         options_.start_angular_speed_radps);
  return measured;
}

}  // namespace waymark
