#pragma once
// How noisy pose measurements are, and a robust online estimate of it from the measurements
// alone.
//
// The estimate rests on one fact: over a few frames (a tenth of a second at 30 fps) a target's
// true path is very nearly a parabola, so the measurement in a frame minus the quadratic
// extrapolation of the three frames before it is almost pure noise, while real motion
// contributes only its jerk (the change of acceleration) times the frame interval cubed. The
// residual is divided by its noise gain (sqrt(20) for evenly spaced frames; the weights come
// from the actual timestamps, so dropped frames are handled), and the standard deviation per
// axis comes from the root mean square of the smallest three quarters of the residuals over a
// sliding window: a few frames of sudden braking or a glitch among them do not move it.

#include <deque>
#include <optional>

#include <Eigen/Core>

#include <waymark/core/rigid3.h>

namespace waymark {

// Standard deviation of the measurement noise of a pose, per axis.
struct PoseNoise {
  // Of the translation along the camera's x, y, z axes, m (depth, z, is usually the largest).
  Eigen::Vector3d translation_m = Eigen::Vector3d::Zero();
  // Of the rotation about the target's own x, y, z axes, rad: measured = truth * exp(noise),
  // noise a rotation vector in the target frame (tilt about the in-plane axes is usually
  // larger than spin about the normal).
  Eigen::Vector3d rotation_rad = Eigen::Vector3d::Zero();
};

class PoseNoiseEstimator {
 public:
  // The estimate comes from the last window_frames residuals; each measurement after the
  // third of an unbroken run adds one. Throws InvalidArgument if window_frames < kMinResiduals.
  explicit PoseNoiseEstimator(int window_frames);

  // Residuals needed before estimate() answers.
  static constexpr int kMinResiduals = 8;

  // Adds the pose measured at time_s, which must be later than the previous one of the run.
  void add(const Rigid3& measured, double time_s);
  // The next measurement does not continue the previous ones (a gap, a new target): no
  // residual spans the break. The residuals collected so far are kept, since the noise is a
  // property of the camera and the target, not of one run.
  void break_run();
  // Forgets everything, residuals included.
  void clear();
  // The noise, once kMinResiduals residuals are in; otherwise nothing.
  std::optional<PoseNoise> estimate() const;

 private:
  struct Sample {
    Rigid3 pose;
    double time_s;
  };
  int window_frames_;
  std::deque<Sample> run_;  // the last three measurements of the current run
  std::deque<Eigen::Matrix<double, 6, 1>> residuals_;  // translation then rotation, normalised
};

}  // namespace waymark
