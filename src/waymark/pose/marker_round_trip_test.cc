// End to end on the shared synthetic generator: render markers with exact ground truth, detect
// them, solve each pose with the default options, compare. What it holds: no flipped pose goes
// unflagged, and the default corner sigma (0.1 px) is no narrower than the detector's corners
// need, so the truth lies within the reported covariance's 95 % bound at least that often.

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include <waymark/core/camera.h>
#include <waymark/core/image_view.h>
#include <waymark/detect/marker_detector.h>
#include <waymark/pose/marker_pose.h>
#include <waymark/sim/marker_views.h>

namespace waymark {
namespace {

struct RoundTrip {
  int solved = 0;
  int ambiguous = 0;
  int flipped = 0;
  int flipped_unflagged = 0;
  int within_chi2_95 = 0;  // of the markers not flagged ambiguous
};

RoundTrip run(MarkerViewSpec spec, int views, std::uint64_t seed) {
  const Camera camera =
      Camera::from_horizontal_fov_deg(spec.horizontal_fov_deg, spec.width_px, spec.height_px);
  MarkerDetectorOptions detector_options;
  detector_options.families = spec.families;
  const MarkerDetector detector(detector_options);
  RoundTrip result;
  for (int v = 0; v < views; ++v) {
    const MarkerView view = random_marker_view(spec, seed + v);
    for (const MarkerDetection& m : detector.detect(view_of(view.rendered.gray))) {
      for (std::size_t i = 0; i < view.markers.size(); ++i) {
        if (view.markers[i].family != m.family || view.markers[i].id != m.id) continue;
        const Rigid3& truth = view.rendered.truth[i].camera_from_target;
        const MarkerPose pose = solve_marker_pose(camera, m.corners_px, spec.marker_side_m);
        ++result.solved;
        const bool flipped = rotation_angle_between_rad(pose.best.camera_from_marker, truth) >
                             rotation_angle_between_rad(pose.alternative.camera_from_marker, truth);
        result.flipped += flipped;
        if (pose.ambiguous) {
          ++result.ambiguous;
          continue;
        }
        result.flipped_unflagged += flipped;
        const PoseVector e = pose_error(pose.best.camera_from_marker, truth);
        result.within_chi2_95 += e.dot(pose.covariance.ldlt().solve(e)) <= 12.59;
      }
    }
  }
  return result;
}

// Every flip flagged; with `covariance`, the truth within the 95 % bound of the covariance of at
// least 92 % of the markers not flagged.
void expect_promise(const RoundTrip& r, const char* bucket, bool covariance) {
  const int unflagged = r.solved - r.ambiguous;
  std::printf(
      "%s: %d markers solved, %d ambiguous, %d flipped, %d of them without the flag; "
      "of the markers not flagged %.1f %% within 12.59 (chi-square 6 dof, 95 %%)\n",
      bucket, r.solved, r.ambiguous, r.flipped, r.flipped_unflagged,
      100.0 * r.within_chi2_95 / std::max(unflagged, 1));
  ASSERT_GT(r.solved, 100);
  EXPECT_EQ(r.flipped_unflagged, 0);
  if (!covariance) return;
  ASSERT_GT(unflagged, 50);
  EXPECT_GE(r.within_chi2_95, 0.92 * unflagged);
}

MarkerViewSpec spec(double min_side_px, double max_side_px, double max_tilt_deg) {
  MarkerViewSpec s;
  s.markers_per_image = 3;
  s.marker_side_m = 0.08;
  s.min_side_px = min_side_px;
  s.max_side_px = max_side_px;
  s.max_tilt_deg = max_tilt_deg;
  s.stressors.noise_sigma_grey = 2;
  return s;
}

TEST(MarkerRoundTrip, SmallMarkersNearlyFrontal) {
  // Nearly all ambiguous: the promise here is the flag.
  expect_promise(run(spec(15, 30, 15), 40, 2001), "15-30 px, tilt 0-15 deg", false);
}

TEST(MarkerRoundTrip, LargerMarkersTilted) {
  expect_promise(run(spec(40, 120, 60), 40, 2002), "40-120 px, tilt 0-60 deg", true);
}

TEST(MarkerRoundTrip, VariedConditions) {
  MarkerViewSpec s = spec(20, 80, 45);
  s.conditions = MarkerViewSpec::Conditions::kVaried;
  s.stressors.noise_sigma_grey = 0;
  expect_promise(run(s, 40, 2003), "20-80 px, tilt 0-45 deg, varied conditions", true);
}

}  // namespace
}  // namespace waymark
