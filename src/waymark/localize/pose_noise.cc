#include <waymark/localize/pose_noise.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <waymark/core/error.h>

namespace waymark {
namespace {

Eigen::Vector3d rotation_vector(const Eigen::Quaterniond& q) {
  return Rigid3(q, Eigen::Vector3d::Zero()).rvec();
}

// Lagrange weights of the quadratic through (t[0], t[1], t[2]) evaluated at t_next.
std::array<double, 3> extrapolation_weights(const std::array<double, 3>& t, double t_next) {
  std::array<double, 3> w{};
  for (int j = 0; j < 3; ++j) {
    double weight = 1;
    for (int m = 0; m < 3; ++m) {
      if (m != j) weight *= (t_next - t[m]) / (t[j] - t[m]);
    }
    w[j] = weight;
  }
  return w;
}

// E[x^2 | |x| <= q] for x ~ N(0, 1) with q chosen so that P(|x| <= q) = kept: what the mean
// square of the smallest fraction `kept` of Gaussian samples is, in units of the variance.
double trimmed_variance_fraction(double kept) {
  double low = 0;
  double high = 10;
  for (int i = 0; i < 60; ++i) {  // bisection for q: P(|x| <= q) = erf(q / sqrt(2))
    const double q = 0.5 * (low + high);
    (std::erf(q / std::numbers::sqrt2) < kept ? low : high) = q;
  }
  const double q = 0.5 * (low + high);
  const double density = std::exp(-0.5 * q * q) / std::sqrt(2 * std::numbers::pi);
  return 1 - 2 * q * density / kept;
}

// The standard deviation of Gaussian samples from the root mean square of the smallest
// three quarters of them: nearly as efficient as the plain RMS (the residuals are few and
// strongly correlated, so efficiency matters), yet a quarter of them may be motion or
// glitches without moving it much.
double robust_sigma(std::vector<double> values) {
  for (double& v : values) v = v * v;
  const std::size_t kept = std::max<std::size_t>(1, (3 * values.size() + 2) / 4);
  const auto end = values.begin() + static_cast<std::ptrdiff_t>(kept);
  std::nth_element(values.begin(), end - 1, values.end());
  double sum = 0;
  for (auto it = values.begin(); it != end; ++it) sum += *it;
  const double kept_fraction = static_cast<double>(kept) / static_cast<double>(values.size());
  return std::sqrt(sum / static_cast<double>(kept) / trimmed_variance_fraction(kept_fraction));
}

}  // namespace

PoseNoiseEstimator::PoseNoiseEstimator(int window_frames) : window_frames_(window_frames) {
  if (window_frames < kMinResiduals) {
    throw InvalidArgument("pose noise window must hold at least " + std::to_string(kMinResiduals) +
                          " frames, got " + std::to_string(window_frames));
  }
}

void PoseNoiseEstimator::add(const Rigid3& measured, double time_s) {
  if (run_.size() == 3) {
    const std::array<double, 3> times{run_[0].time_s, run_[1].time_s, run_[2].time_s};
    const std::array<double, 3> w = extrapolation_weights(times, time_s);
    const double gain = std::sqrt(1 + w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    // Rotations as rotation vectors in the frame of the latest previous measurement, where the
    // four of them lie close together.
    const Eigen::Quaterniond reference_inverse = run_[2].pose.rotation().conjugate();
    Eigen::Vector3d translation_m = measured.translation_m();
    Eigen::Vector3d rotation_rad = rotation_vector(reference_inverse * measured.rotation());
    for (int j = 0; j < 3; ++j) {
      translation_m -= w[j] * run_[j].pose.translation_m();
      rotation_rad -= w[j] * rotation_vector(reference_inverse * run_[j].pose.rotation());
    }
    Eigen::Matrix<double, 6, 1> residual;
    residual << translation_m / gain, rotation_rad / gain;
    residuals_.push_back(residual);
    if (static_cast<int>(residuals_.size()) > window_frames_) residuals_.pop_front();
    run_.pop_front();
  }
  run_.push_back({measured, time_s});
}

void PoseNoiseEstimator::break_run() { run_.clear(); }

void PoseNoiseEstimator::clear() {
  run_.clear();
  residuals_.clear();
}

std::optional<PoseNoise> PoseNoiseEstimator::estimate() const {
  if (static_cast<int>(residuals_.size()) < kMinResiduals) return std::nullopt;
  Eigen::Matrix<double, 6, 1> sigma;
  std::vector<double> component(residuals_.size());
  for (int axis = 0; axis < 6; ++axis) {
    for (std::size_t i = 0; i < residuals_.size(); ++i) component[i] = residuals_[i](axis);
    sigma(axis) = robust_sigma(component);
  }
  PoseNoise noise;
  noise.translation_m = sigma.head<3>();
  noise.rotation_rad = sigma.tail<3>();
  return noise;
}

}  // namespace waymark
