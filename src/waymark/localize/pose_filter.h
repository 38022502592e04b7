#pragma once
// A temporal filter for a target's pose over video: it removes frame-to-frame jitter while the
// target is still and follows real motion without lag. It is a One Euro filter (Casiez, Roussel
// & Vogel, "1 Euro Filter", CHI 2012) applied to the translation as a 3-vector and to the
// rotation on the manifold (the step from the last filtered rotation, as a rotation vector):
// a low-pass whose cutoff frequency rises with the measured speed, so slow drift is smoothed
// hard and fast motion passes through.
//
// The filter only ever answers for a frame in which the target was measured. A frame without
// a measurement must call reset() (the caller then reports that frame as not detected); the
// next measurement starts afresh, as does one that comes after more than max_gap_s.

#include <optional>

#include <waymark/core/rigid3.h>

namespace waymark {

struct PoseFilterOptions {
  // Cutoff at rest, Hz. Lower = steadier still pose, slower to follow slow motion. Default 0.5.
  double min_cutoff_hz = 0.5;
  // How fast the cutoff rises with translation speed, Hz per (m/s). Higher = less lag when the
  // target moves, more jitter left in motion. Default 30: at 0.5 m/s the cutoff is 15.5 Hz.
  double translation_speed_gain_hz_per_mps = 30;
  // The same for rotation, Hz per (rad/s). Default 30.
  double rotation_speed_gain_hz_per_radps = 30;
  // Cutoff of the low-pass on the speed estimate itself, Hz. Lower = steadier cutoff at rest,
  // slower to notice that motion started. Default 0.7 (the paper suggests 1).
  double speed_cutoff_hz = 0.7;
  // A measurement arriving later than this after the previous one restarts the filter, s.
  double max_gap_s = 0.5;
  // Throws InvalidArgument naming the first field that is not positive and finite.
  void validate() const;
};

class PoseFilter {
 public:
  explicit PoseFilter(PoseFilterOptions options = {});

  // Feeds the pose measured in the frame taken at time_s and returns the filtered pose for
  // that frame. A time not after the previous one restarts the filter (a new video).
  Rigid3 update(const Rigid3& measured, double time_s);
  // Forget the history: the target was not seen in a frame.
  void reset();
  bool has_history() const { return last_.has_value(); }

 private:
  struct State {
    Rigid3 pose;
    Eigen::Vector3d velocity_mps;
    Eigen::Vector3d angular_velocity_radps;
    double time_s;
  };
  PoseFilterOptions options_;
  std::optional<State> last_;
};

}  // namespace waymark
