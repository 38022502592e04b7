// End to end on the shared synthetic generator: render a board with exact ground truth, detect
// it, solve its pose, compare. The figures are the checkerboard issue's promise: every board
// whose squares are at least 8 px is found and correctly ordered, corner RMSE <= 0.05 px
// without noise and <= 0.15 px with noise sigma 5 grey levels, translation error <= 0.5 % of
// the distance; 640x480 and 1280x720, boards at 0.3-3 m and 0-60 degrees of tilt.

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <waymark/boards/checkerboard.h>
#include <waymark/boards/checkerboard_detector.h>
#include <waymark/core/camera.h>
#include <waymark/core/image_view.h>
#include <waymark/pose/planar_pose.h>
#include <waymark/sim/checkerboard_views.h>

namespace waymark {
namespace {

struct RoundTrip {
  int eligible = 0;  // views whose squares are >= 8 px
  int found_in_order = 0;
  double corner_rmse_px = 0;
  double worst_translation_error_fraction = 0;
  std::string misses;  // one line per eligible view not found in order, for the failure message
};

RoundTrip run(int width_px, int height_px, double noise_sigma_grey, int views, std::uint64_t seed) {
  CheckerboardViewSpec spec;
  spec.grid = {9, 6};
  spec.square_m = 0.03;
  spec.width_px = width_px;
  spec.height_px = height_px;
  spec.conditions = CheckerboardViewSpec::Conditions::kClean;
  spec.noise_sigma_grey = noise_sigma_grey;
  const Camera camera =
      Camera::from_horizontal_fov_deg(spec.horizontal_fov_deg, width_px, height_px);
  const Checkerboard board(spec.grid, spec.square_m);
  const CheckerboardDetector detector(spec.grid);
  RoundTrip result;
  double sum_sq = 0;
  int corners = 0;
  int index = -1;
  for (const CheckerboardView& view : random_checkerboard_views(spec, views, seed)) {
    ++index;
    std::ostringstream what;
    what << "view " << index << " (seed " << seed + index << "): distance " << view.distance_m
         << " m, tilt " << view.tilt_deg << " deg, min square " << view.min_square_px << " px: ";
    if (view.min_square_px < 8) continue;
    ++result.eligible;
    const auto detection = detector.detect(view_of(view.rendered.gray));
    if (!detection) {
      result.misses += what.str() + "not found\n";
      continue;
    }
    const TargetTruth& truth = view.rendered.truth.front();
    double view_sum_sq = 0;
    double worst_px = 0;
    for (std::size_t i = 0; i < truth.keypoints_px.size(); ++i) {
      const double d = (detection->corners_px[i] - truth.keypoints_px[i]).norm();
      view_sum_sq += d * d;
      worst_px = std::max(worst_px, d);
    }
    if (worst_px > 1.0) {  // not in the printed order (or not this board)
      what << "a corner is " << worst_px << " px off\n";
      result.misses += what.str();
      continue;
    }
    ++result.found_in_order;
    sum_sq += view_sum_sq;
    corners += static_cast<int>(truth.keypoints_px.size());
    const PlanarPose pose =
        solve_planar_pose(camera, board.corners_in_board(), detection->corners_px);
    const double error_fraction =
        (pose.camera_from_target.translation_m() - truth.camera_from_target.translation_m())
            .norm() /
        truth.camera_from_target.translation_m().norm();
    result.worst_translation_error_fraction =
        std::max(result.worst_translation_error_fraction, error_fraction);
  }
  result.corner_rmse_px = corners > 0 ? std::sqrt(sum_sq / corners) : NAN;
  return result;
}

void expect_promise(const RoundTrip& r, double max_rmse_px) {
  // The figures, for the record (quoted in the closing note).
  std::printf(
      "eligible views (squares >= 8 px wide): %d, found in printed order: %d, corner "
      "RMSE %.4f px, worst translation error %.3f %% of the distance\n",
      r.eligible, r.found_in_order, r.corner_rmse_px, 100 * r.worst_translation_error_fraction);
  ASSERT_GT(r.eligible, 10);
  EXPECT_EQ(r.found_in_order, r.eligible) << r.misses;
  EXPECT_LE(r.corner_rmse_px, max_rmse_px);
  EXPECT_LE(r.worst_translation_error_fraction, 0.005);
}

TEST(CheckerboardRoundTrip, Vga_NoNoise) { expect_promise(run(640, 480, 0.0, 30, 1001), 0.05); }
TEST(CheckerboardRoundTrip, Vga_Noise5) { expect_promise(run(640, 480, 5.0, 30, 1002), 0.15); }
TEST(CheckerboardRoundTrip, Hd_NoNoise) { expect_promise(run(1280, 720, 0.0, 20, 1003), 0.05); }
TEST(CheckerboardRoundTrip, Hd_Noise5) { expect_promise(run(1280, 720, 5.0, 20, 1004), 0.15); }

}  // namespace
}  // namespace waymark
