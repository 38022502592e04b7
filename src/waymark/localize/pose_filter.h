#pragma once
// A temporal filter for a target's pose over video that knows how noisy the measurements are
// and smooths only that: it removes frame-to-frame jitter while the target is still or moving
// steadily, and follows braking, turning and tilting without lag.
//
// Model. Translation (camera axes, m) and rotation (a rotation vector in the target's own
// frame, rad, about the current estimate) are each tracked by an IMM of three Kalman filters
// (motion_imm.h): a constant-velocity "steady" model that allows only tiny accelerations, a
// constant-acceleration model for sustained braking and turning, and a constant-velocity
// "manoeuvre" model that allows what a kart or an AGV does (a few m/s^2, a few rad/s^2). How much
// to trust a measurement comes from its noise: given by the caller per measurement, or else
// estimated online from the measurements themselves (pose_noise.h). So when measurements are nearly
// exact the output is nearly the measurement, and when they are noisy and the motion steady, the
// output is the smoothed path.
//
// Restarts. The filter only ever answers for a frame in which the target was measured: a frame
// without a measurement must call reset() (the caller then reports that frame as not detected).
// The filter starts afresh, returning the measurement as it is, after reset(), after a gap of
// more than max_gap_s, when time does not increase (a new video), and when a measurement lies
// far beyond any motion the manoeuvre model allows (a different target, a flipped pose):
// such a jump is followed at once instead of being smoothed in. Until the noise is known (the
// first PoseNoiseEstimator::kMinResiduals + 3 frames of a video, when the caller gives none)
// measurements are passed through unchanged.
//
// Measured (pose_filter_test.cc, 30 fps, noise 3 mm and 0.004 rad per axis): at rest the
// jitter drops to ~0.35x; a kart closing at 1 m/s, turning at 0.5 rad/s and braking at
// 2 m/s^2 keeps ~0.65x of the jitter with a mean lag along the motion of ~0.5 mm; with
// nearly exact measurements (1e-5) the output stays within ~2x of the measurement's error.

#include <optional>

#include <waymark/core/rigid3.h>
#include <waymark/localize/motion_imm.h>
#include <waymark/localize/pose_noise.h>

namespace waymark {

struct PoseFilterOptions {
  // How much acceleration each constant-velocity model allows, as the RMS acceleration
  // averaged over one second.
  // Steady: the "coasting" model that does the smoothing. To average jitter over about a
  // second the path must be nearly straight over that second, hence the tiny value; real
  // accelerations are handed to the other models within a few frames. Lower = a stiller pose
  // at rest and in steady motion, a little more lag at the start of a manoeuvre.
  // Manoeuvre: the model that follows any sudden change, and the one the restart gate uses.
  // Higher = less lag in sharp manoeuvres, more jitter left in them, fewer restarts.
  // Defaults 0.003 m/s^2 and 3 m/s^2 (a kart or an AGV brakes at 2-5 m/s^2).
  double steady_acceleration_mps2 = 0.003;
  double manoeuvre_acceleration_mps2 = 3.0;
  // The same for rotation, rad/s^2. Defaults 0.003 and 3 (a kart weaving at 25 degrees and
  // 0.6 Hz reaches 6 rad/s^2 at the peaks).
  double steady_angular_acceleration_radps2 = 0.003;
  double manoeuvre_angular_acceleration_radps2 = 3.0;
  // Strength of the jerk (change of acceleration) the constant-acceleration model allows, as
  // its RMS averaged over one second: it follows sustained braking or turning without the lag
  // of a constant-velocity model. Higher = quicker to lock onto a new acceleration, noisier
  // while doing so. Defaults 10 m/s^3, 10 rad/s^3.
  double sustained_jerk_mps3 = 10.0;
  double sustained_angular_jerk_radps3 = 10.0;
  // How often the motion is expected to leave the model it follows for another, Hz. Higher =
  // quicker to stop smoothing when a manoeuvre starts, less smoothing at rest (at 0.5 Hz the
  // jitter left at rest is ~1.2x that at 0.2 Hz). Default 0.2.
  double mode_switch_rate_hz = 0.2;
  // A measurement whose innovation is more than this many standard deviations (Mahalanobis
  // distance over the 3 axes, translation or rotation) from the manoeuvre model's prediction
  // restarts the filter. Lower = restarts on smaller glitches; higher = smooths bigger jumps
  // in. Default 8.
  double restart_gate_sigmas = 8.0;
  // Speed the first measurement after a restart may have, m/s and rad/s: the spread of the
  // velocity the filter starts with. Defaults 3 m/s, 3 rad/s.
  double start_speed_mps = 3.0;
  double start_angular_speed_radps = 3.0;
  // A measurement arriving later than this after the previous one restarts the filter, s.
  // Default 0.5.
  double max_gap_s = 0.5;
  // Frames over which the measurement noise is estimated when the caller does not give it.
  // Longer = a steadier estimate, slower to follow a change of noise (the target coming
  // closer). At least PoseNoiseEstimator::kMinResiduals. Default 60 (2 s at 30 fps).
  int noise_window_frames = 60;
  // Throws InvalidArgument naming the first field that is out of range, and why.
  void validate() const;
};

class PoseFilter {
 public:
  explicit PoseFilter(PoseFilterOptions options = {});

  // Feeds the pose measured in the frame taken at time_s and returns the filtered pose for
  // that frame. The noise of the measurement is estimated from the recent measurements.
  Rigid3 update(const Rigid3& measured, double time_s);
  // The same with the measurement's noise given by the caller (e.g. propagated from the
  // reprojection RMS through the pose solver); every component must be finite and >= 0.
  Rigid3 update(const Rigid3& measured, double time_s, const PoseNoise& noise);
  // Forget the history: the target was not seen in a frame. The noise estimate is kept (it is
  // a property of the camera and the target) but no residual spans the loss.
  void reset();
  // True while the filter is smoothing: it has a motion state to carry to the next frame.
  bool has_history() const { return state_.has_value(); }

 private:
  struct State {
    MotionImm translation;
    MotionImm rotation;
    // The rotation estimate; the rotation IMM tracks offsets from it in its own frame.
    Eigen::Quaterniond reference;
    double time_s;
  };
  Rigid3 filter(const Rigid3& measured, double time_s, const std::optional<PoseNoise>& noise);
  Rigid3 start(const Rigid3& measured, double time_s, const PoseNoise& noise);

  PoseFilterOptions options_;
  PoseNoiseEstimator noise_estimator_;
  std::optional<State> state_;
  std::optional<double> last_time_s_;
};

}  // namespace waymark
