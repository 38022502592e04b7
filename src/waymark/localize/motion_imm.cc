#include <waymark/localize/motion_imm.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

namespace waymark {
namespace {

// Transition and process noise of one model over dt_s. A constant-velocity model keeps no
// acceleration: it predicts it as zero with no spread, so mixing from it tells the
// constant-acceleration model "no acceleration known".
void model_matrices(const MotionModel& model, double dt_s, Eigen::Matrix3d& f, Eigen::Matrix3d& q) {
  const double t = dt_s;
  const double density = model.strength * model.strength;
  if (model.kind == MotionModel::Kind::kConstantVelocity) {
    f << 1, t, 0, 0, 1, 0, 0, 0, 0;
    q << t * t * t / 3, t * t / 2, 0, t * t / 2, t, 0, 0, 0, 0;
  } else {
    f << 1, t, t * t / 2, 0, 1, t, 0, 0, 1;
    q << std::pow(t, 5) / 20, std::pow(t, 4) / 8, t * t * t / 6, std::pow(t, 4) / 8, t * t * t / 3,
        t * t / 2, t * t * t / 6, t * t / 2, t;
  }
  q *= density;
}

}  // namespace

MotionImm::MotionImm(std::vector<MotionModel> models, double switch_rate_hz)
    : models_(std::move(models)),
      switch_rate_hz_(switch_rate_hz),
      states_(models_.size()),
      probability_(models_.size(), 1.0 / static_cast<double>(models_.size())) {}

void MotionImm::start(const Eigen::Vector3d& z, const Eigen::Vector3d& noise_std,
                      double velocity_std) {
  for (State& state : states_) {
    for (int a = 0; a < 3; ++a) {
      state[a].x = Eigen::Vector3d(z(a), 0, 0);
      state[a].p =
          Eigen::Vector3d(noise_std(a) * noise_std(a), velocity_std * velocity_std, 0).asDiagonal();
    }
  }
  std::fill(probability_.begin(), probability_.end(), 1.0 / static_cast<double>(states_.size()));
}

bool MotionImm::update(const Eigen::Vector3d& z, const Eigen::Vector3d& noise_std, double dt_s,
                       double gate) {
  const std::size_t n = states_.size();
  // Mixing: each model starts from a blend of all, weighted by the chance that the motion
  // followed each of them a moment ago and has switched since.
  const double stay = n > 1 ? std::exp(-switch_rate_hz_ * dt_s) : 1.0;
  const double leave = n > 1 ? (1 - stay) / static_cast<double>(n - 1) : 0;
  const auto transition = [&](std::size_t from, std::size_t to) {
    return from == to ? stay : leave;
  };
  std::vector<double> predicted_probability(n, 0);
  std::vector<State> mixed(n);
  std::vector<double> weight(n);
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t i = 0; i < n; ++i) {
      predicted_probability[j] += transition(i, j) * probability_[i];
    }
    for (std::size_t i = 0; i < n; ++i) {
      weight[i] = transition(i, j) * probability_[i] / predicted_probability[j];
    }
    for (int a = 0; a < 3; ++a) {
      Eigen::Vector3d x = Eigen::Vector3d::Zero();
      for (std::size_t i = 0; i < n; ++i) x += weight[i] * states_[i][a].x;
      Eigen::Matrix3d p = Eigen::Matrix3d::Zero();
      for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector3d d = states_[i][a].x - x;
        p += weight[i] * (states_[i][a].p + d * d.transpose());
      }
      mixed[j][a] = {x, p};
    }
  }

  for (std::size_t j = 0; j < n; ++j) {
    Eigen::Matrix3d f;
    Eigen::Matrix3d q;
    model_matrices(models_[j], dt_s, f, q);
    for (Axis& axis : mixed[j]) {
      axis.x = f * axis.x;
      axis.p = f * axis.p * f.transpose() + q;
    }
  }

  // Gate on the last model, the one that allows the most motion.
  double distance_squared = 0;
  for (int a = 0; a < 3; ++a) {
    const Axis& axis = mixed.back()[a];
    const double s = axis.p(0, 0) + noise_std(a) * noise_std(a);
    const double innovation = z(a) - axis.x(0);
    distance_squared += innovation * innovation / s;
  }
  if (!(distance_squared <= gate * gate)) return false;

  // Kalman update of each model and its likelihood.
  std::vector<double> log_likelihood(n, 0);
  for (std::size_t j = 0; j < n; ++j) {
    for (int a = 0; a < 3; ++a) {
      Axis& axis = mixed[j][a];
      const double s = axis.p(0, 0) + noise_std(a) * noise_std(a);
      const double innovation = z(a) - axis.x(0);
      const Eigen::Vector3d gain = axis.p.col(0) / s;
      axis.x += gain * innovation;
      axis.p -= gain * axis.p.row(0);
      log_likelihood[j] -= 0.5 * (innovation * innovation / s + std::log(2 * std::numbers::pi * s));
    }
  }
  const double best = *std::max_element(log_likelihood.begin(), log_likelihood.end());
  double total = 0;
  for (std::size_t j = 0; j < n; ++j) {
    probability_[j] = predicted_probability[j] * std::exp(log_likelihood[j] - best);
    total += probability_[j];
  }
  for (double& p : probability_) p /= total;
  states_ = std::move(mixed);
  return true;
}

void MotionImm::shift(const Eigen::Vector3d& delta) {
  for (State& state : states_) {
    for (int a = 0; a < 3; ++a) state[a].x(0) -= delta(a);
  }
}

Eigen::Vector3d MotionImm::position() const {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  for (std::size_t j = 0; j < states_.size(); ++j) {
    for (int a = 0; a < 3; ++a) position(a) += probability_[j] * states_[j][a].x(0);
  }
  return position;
}

}  // namespace waymark
