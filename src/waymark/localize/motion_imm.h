#pragma once
// An interacting multiple model (IMM) filter (Blom & Bar-Shalom, IEEE TAC 1988) on three
// independent axes: a bank of Kalman filters on position, velocity and acceleration that share
// the measurement noise and differ in the motion they expect. Constant-velocity models, driven
// by white-noise acceleration, range from a "steady" one that smooths hard to a "manoeuvre"
// one that follows any sudden change; a constant-acceleration model, driven by white-noise
// jerk, follows sustained braking and turning without lag. Each frame they are mixed by how
// well each predicted the measurement, so the filter smooths while the motion is steady and
// stops smoothing (rather than lagging) as soon as it changes. The three axes share one set of
// model probabilities: a manoeuvre seen on one axis opens up all three.
//
// "Position" is whatever the caller measures: metres for a translation, radians for a rotation
// vector in a local tangent space (the caller re-centres it with shift()).

#include <array>
#include <vector>

#include <Eigen/Core>

namespace waymark {

struct MotionModel {
  enum class Kind { kConstantVelocity, kConstantAcceleration };
  Kind kind = Kind::kConstantVelocity;
  // Strength of the white noise that drives the model, as its RMS averaged over one second
  // (the spectral density is its square times 1 s): acceleration for constant velocity, in
  // position units per s^2; jerk for constant acceleration, per s^3. Positive.
  double strength = 1;
};

class MotionImm {
 public:
  // models: at least one; the last is the one used for gating (the most permissive).
  // switch_rate_hz: rate at which the motion is expected to leave the model it follows.
  MotionImm(std::vector<MotionModel> models, double switch_rate_hz);

  // Starts at position z at rest, uncertain by noise_std per axis and by velocity_std.
  void start(const Eigen::Vector3d& z, const Eigen::Vector3d& noise_std, double velocity_std);
  // Advances by dt_s and checks z against the last model's prediction. If the Mahalanobis
  // distance of the innovation is above gate, the state is left untouched and false returned
  // (the caller restarts); otherwise z is taken in and true returned.
  bool update(const Eigen::Vector3d& z, const Eigen::Vector3d& noise_std, double dt_s, double gate);
  // Moves the origin of positions by delta: every position becomes position - delta.
  void shift(const Eigen::Vector3d& delta);

  // The combined estimate of the position.
  Eigen::Vector3d position() const;

 private:
  struct Axis {
    Eigen::Vector3d x;  // position, velocity, acceleration
    Eigen::Matrix3d p;  // covariance
  };
  using State = std::array<Axis, 3>;
  std::vector<MotionModel> models_;
  double switch_rate_hz_;
  std::vector<State> states_;
  std::vector<double> probability_;
};

}  // namespace waymark
