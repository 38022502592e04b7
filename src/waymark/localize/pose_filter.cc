#include <waymark/localize/pose_filter.h>

#include <cmath>
#include <numbers>
#include <string>

#include <waymark/core/error.h>

namespace waymark {
namespace {

// Smoothing factor of a first-order low-pass with the given cutoff for a step of dt.
double alpha_for(double cutoff_hz, double dt_s) {
  const double tau_s = 1.0 / (2 * std::numbers::pi * cutoff_hz);
  return 1.0 / (1.0 + tau_s / dt_s);
}

Eigen::Vector3d rotation_vector(const Eigen::Quaterniond& q) {
  return Rigid3(q, Eigen::Vector3d::Zero()).rvec();
}

Eigen::Quaterniond from_rotation_vector(const Eigen::Vector3d& v) {
  return Rigid3::from_rvec_tvec(v, Eigen::Vector3d::Zero()).rotation();
}

}  // namespace

void PoseFilterOptions::validate() const {
  const auto check = [](double value, const char* name) {
    if (!(value > 0) || !std::isfinite(value)) {
      throw InvalidArgument(std::string("pose filter option ") + name + " must be positive, got " +
                            std::to_string(value));
    }
  };
  check(min_cutoff_hz, "min_cutoff_hz");
  check(translation_speed_gain_hz_per_mps, "translation_speed_gain_hz_per_mps");
  check(rotation_speed_gain_hz_per_radps, "rotation_speed_gain_hz_per_radps");
  check(speed_cutoff_hz, "speed_cutoff_hz");
  check(max_gap_s, "max_gap_s");
}

PoseFilter::PoseFilter(PoseFilterOptions options) : options_(options) { options_.validate(); }

void PoseFilter::reset() { last_.reset(); }

Rigid3 PoseFilter::update(const Rigid3& measured, double time_s) {
  if (!last_ || !(time_s > last_->time_s) || time_s - last_->time_s > options_.max_gap_s) {
    last_ = State{measured, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), time_s};
    return measured;
  }
  State& s = *last_;
  const double dt_s = time_s - s.time_s;
  const double speed_alpha = alpha_for(options_.speed_cutoff_hz, dt_s);

  // Translation.
  const Eigen::Vector3d step_m = measured.translation_m() - s.pose.translation_m();
  s.velocity_mps += speed_alpha * (step_m / dt_s - s.velocity_mps);
  const double translation_cutoff_hz =
      options_.min_cutoff_hz + options_.translation_speed_gain_hz_per_mps * s.velocity_mps.norm();
  const Eigen::Vector3d translation_m =
      s.pose.translation_m() + alpha_for(translation_cutoff_hz, dt_s) * step_m;

  // Rotation: the step from the filtered rotation to the measured one, in the filtered frame.
  const Eigen::Vector3d step_rad =
      rotation_vector(s.pose.rotation().conjugate() * measured.rotation());
  s.angular_velocity_radps += speed_alpha * (step_rad / dt_s - s.angular_velocity_radps);
  const double rotation_cutoff_hz =
      options_.min_cutoff_hz +
      options_.rotation_speed_gain_hz_per_radps * s.angular_velocity_radps.norm();
  const Eigen::Quaterniond rotation =
      s.pose.rotation() * from_rotation_vector(alpha_for(rotation_cutoff_hz, dt_s) * step_rad);

  s.pose = Rigid3(rotation, translation_m);
  s.time_s = time_s;
  return s.pose;
}

}  // namespace waymark
