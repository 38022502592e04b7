#include <waymark/pose/marker_pose.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include <waymark/core/error.h>
#include <waymark/markers/marker_geometry.h>
#include <waymark/markers/test_rng_test.h>
#include <waymark/pose/planar_pose.h>

namespace waymark {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180;

Camera distorted_camera() {
  Distortion d;
  d.k1 = -0.25;
  d.k2 = 0.08;
  d.p1 = 1e-3;
  d.p2 = -5e-4;
  return Camera(610, 605, 322, 238, 640, 480, d);
}

// A marker whose centre is seen at `centre_px`, `distance_m` along the optical axis, its normal
// tilted by `tilt_deg` from facing the camera about an in-plane axis at `tilt_axis_deg`, turned
// by `spin_deg` in its plane.
Rigid3 marker_pose(const Camera& camera, const Eigen::Vector2d& centre_px, double distance_m,
                   double tilt_deg, double tilt_axis_deg, double spin_deg) {
  const Eigen::Matrix3d facing = Eigen::Vector3d(1, -1, -1).asDiagonal();  // y up, z to camera
  const Eigen::Vector3d axis(std::cos(tilt_axis_deg * kDegToRad),
                             std::sin(tilt_axis_deg * kDegToRad), 0);
  const Eigen::Matrix3d rotation =
      Eigen::AngleAxisd(tilt_deg * kDegToRad, axis).toRotationMatrix() *
      Eigen::AngleAxisd(spin_deg * kDegToRad, Eigen::Vector3d::UnitZ()).toRotationMatrix() * facing;
  const Eigen::Vector3d ray = camera.ray(centre_px);
  return Rigid3(Eigen::Quaterniond(rotation), ray * (distance_m / ray.z()));
}

std::array<Eigen::Vector2d, 4> project_corners(const Camera& camera, const Rigid3& truth,
                                               double side_m) {
  std::array<Eigen::Vector2d, 4> px;
  const auto corners = marker_corners_in_marker(side_m);
  for (int i = 0; i < 4; ++i) px[i] = *camera.project(truth * corners[i]);
  return px;
}

std::array<Eigen::Vector2d, 4> with_noise(std::array<Eigen::Vector2d, 4> px, double sigma_px,
                                          std::mt19937_64& rng) {
  std::normal_distribution<double> noise(0, sigma_px);
  for (auto& p : px) p += Eigen::Vector2d(noise(rng), noise(rng));
  return px;
}

double mahalanobis2(const MarkerPose& pose, const Rigid3& truth) {
  const PoseVector e = pose_error(pose.best.camera_from_marker, truth);
  return e.dot(pose.covariance.ldlt().solve(e));
}

// A small, far, nearly frontal marker: 10..25 px across, tilted 0..15 degrees, anywhere but
// the image's outer 100 px.
Rigid3 random_ambiguous_scene(const Camera& camera, double side_m, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> side_px(10, 25), tilt_deg(0, 15), angle_deg(0, 360),
      u_px(100, 540), v_px(100, 380);
  const double distance_m = camera.fx_px() * side_m / side_px(rng);
  return marker_pose(camera, {u_px(rng), v_px(rng)}, distance_m, tilt_deg(rng), angle_deg(rng),
                     angle_deg(rng));
}

bool best_is_wrong(const MarkerPose& pose, const Rigid3& truth) {
  return rotation_angle_between_rad(pose.best.camera_from_marker, truth) >
         rotation_angle_between_rad(pose.alternative.camera_from_marker, truth);
}

TEST(MarkerPose, ExactCornersGiveTheTruePoseThroughDistortion) {
  const Camera camera = distorted_camera();
  const double side_m = 0.08;
  struct Case {
    Eigen::Vector2d centre_px;
    double distance_m, tilt_deg, tilt_axis_deg, spin_deg;
  };
  // Near a corner of the image (strong distortion), frontal, steep, close and far.
  for (const Case& c : {Case{{80, 60}, 0.5, 30, 20, 10}, Case{{322, 238}, 1.0, 0, 0, 45},
                        Case{{560, 400}, 0.3, 60, 120, 200}, Case{{300, 200}, 2.0, 10, 250, 300}}) {
    const Rigid3 truth =
        marker_pose(camera, c.centre_px, c.distance_m, c.tilt_deg, c.tilt_axis_deg, c.spin_deg);
    const MarkerPose pose =
        solve_marker_pose(camera, project_corners(camera, truth, side_m), side_m);
    EXPECT_LT(rotation_angle_between_rad(pose.best.camera_from_marker, truth), 1e-6)
        << "tilt " << c.tilt_deg;
    EXPECT_LT((pose.best.camera_from_marker.translation_m() - truth.translation_m()).norm(),
              1e-6 * c.distance_m);
    EXPECT_LT(pose.best.reprojection_rms_px, 1e-5);
    EXPECT_LE(pose.best.reprojection_rms_px, pose.alternative.reprojection_rms_px);
  }
}

TEST(MarkerPose, SmallFarFrontalMarkerGivesTwoDistinctSolutionsAndIsAmbiguous) {
  // 5 cm at 2 m (15 px), tilted 8 degrees: the mirrored pose fits the exact corners to a few
  // hundredths of a pixel, under the detector's corner noise.
  const Camera camera = distorted_camera();
  const double side_m = 0.05;
  const Rigid3 truth = marker_pose(camera, {300, 260}, 2.0, 8, 30, 70);
  const MarkerPose pose = solve_marker_pose(camera, project_corners(camera, truth, side_m), side_m);
  EXPECT_LT(rotation_angle_between_rad(pose.best.camera_from_marker, truth), 1e-5);
  EXPECT_GT(
      rotation_angle_between_rad(pose.best.camera_from_marker, pose.alternative.camera_from_marker),
      10 * kDegToRad);
  EXPECT_TRUE(pose.alternative_refined);
  EXPECT_LT(pose.alternative.reprojection_rms_px, pose.corner_sigma_px);
  EXPECT_TRUE(pose.ambiguous);
}

TEST(MarkerPose, ClearlyTiltedCloseMarkerIsNotAmbiguous) {
  // 8 cm at 0.4 m (120 px), tilted 40 degrees, with the default noise on the corners: the
  // mirrored pose misses the corners by pixels.
  const Camera camera = distorted_camera();
  auto rng = testing::test_rng();
  const double side_m = 0.08;
  const Rigid3 truth = marker_pose(camera, {250, 300}, 0.4, 40, 100, 30);
  for (int trial = 0; trial < 100; ++trial) {
    const auto corners_px = with_noise(project_corners(camera, truth, side_m), 0.1, rng);
    const MarkerPose pose = solve_marker_pose(camera, corners_px, side_m);
    EXPECT_FALSE(pose.ambiguous) << "ratio " << pose.ambiguity_ratio;
    EXPECT_LT(pose.ambiguity_ratio, 0.1);
    EXPECT_FALSE(best_is_wrong(pose, truth));
  }
}

// The sweep that sets MarkerPoseOptions::ambiguity_min_chi2: small, far, nearly frontal markers
// with corner noise of known sigma, given to the solver. Whenever the best is the wrong one of the
// pair it must be flagged. The lowest ambiguity ratio among the wrong choices is printed too:
// a test on the ratio alone would have to flag every marker whose ratio is above it.
TEST(MarkerPoseAmbiguity, EveryWrongChoiceIsFlagged) {
  const Camera camera = distorted_camera();
  auto rng = testing::test_rng();
  const double side_m = 0.05;
  const int trials = 2000;
  for (const double sigma_px : {0.05, 0.1, 0.2, 0.3}) {
    MarkerPoseOptions options;
    options.corner_sigma_px = sigma_px;
    int wrong = 0, wrong_flagged = 0, flagged = 0, kept_closed_form = 0;
    double lowest_wrong_ratio = 1, largest_wrong_chi2 = 0;
    for (int trial = 0; trial < trials; ++trial) {
      const Rigid3 truth = random_ambiguous_scene(camera, side_m, rng);
      const auto corners_px = with_noise(project_corners(camera, truth, side_m), sigma_px, rng);
      const MarkerPose pose = solve_marker_pose(camera, corners_px, side_m, options);
      ASSERT_GE(rotation_angle_between_rad(pose.best.camera_from_marker,
                                           pose.alternative.camera_from_marker),
                PlanarPose::kCollapseAngleRad);
      kept_closed_form += !pose.alternative_refined;
      flagged += pose.ambiguous;
      if (!best_is_wrong(pose, truth)) continue;
      ++wrong;
      wrong_flagged += pose.ambiguous;
      lowest_wrong_ratio = std::min(lowest_wrong_ratio, pose.ambiguity_ratio);
      const double sigma2 = pose.corner_sigma_px * pose.corner_sigma_px;
      largest_wrong_chi2 =
          std::max(largest_wrong_chi2, 4 *
                                           (std::pow(pose.alternative.reprojection_rms_px, 2) -
                                            std::pow(pose.best.reprojection_rms_px, 2)) /
                                           sigma2);
    }
    std::printf(
        "corner sigma %.2f px: best is the wrong one in %d of %d (%.1f %%), flagged when wrong "
        "%d of %d; flagged overall %.1f %%; alternative kept unrefined %d; lowest ratio when "
        "wrong %.3f, largest chi2 gap when wrong %.2f\n",
        sigma_px, wrong, trials, 100.0 * wrong / trials, wrong_flagged, wrong,
        100.0 * flagged / trials, kept_closed_form, lowest_wrong_ratio, largest_wrong_chi2);
    EXPECT_GT(wrong, 0);
    EXPECT_EQ(wrong_flagged, wrong);
  }
}

// The same with the default options (corner sigma 0.1 px, raised by the residuals) when the
// corners are noisier than that default: the residual estimate has to make up the difference.
TEST(MarkerPoseAmbiguity, DefaultSigmaUnderNoisierCorners) {
  const Camera camera = distorted_camera();
  auto rng = testing::test_rng();
  const double side_m = 0.05;
  const int trials = 2000;
  for (const double sigma_px : {0.1, 0.2, 0.3}) {
    int wrong = 0, wrong_flagged = 0;
    for (int trial = 0; trial < trials; ++trial) {
      const Rigid3 truth = random_ambiguous_scene(camera, side_m, rng);
      const auto corners_px = with_noise(project_corners(camera, truth, side_m), sigma_px, rng);
      const MarkerPose pose = solve_marker_pose(camera, corners_px, side_m);
      if (!best_is_wrong(pose, truth)) continue;
      ++wrong;
      wrong_flagged += pose.ambiguous;
    }
    std::printf("true sigma %.2f px, default options: wrong %d of %d, flagged when wrong %d\n",
                sigma_px, wrong, trials, wrong_flagged);
    EXPECT_EQ(wrong_flagged, wrong);
  }
}

// Repeated noise on fixed, unambiguous scenes: the Mahalanobis distance of the truth under the
// reported covariance is chi-square with 6 dof, within 12.59 in 95 % of trials when the
// covariance is honest; 92..98 % is the promise (issue 14).
struct HonestyScene {
  double side_px, tilt_deg, tilt_axis_deg, spin_deg;
  Eigen::Vector2d centre_px;
};
constexpr double kHonestySideM = 0.08;
const HonestyScene kHonestyScenes[] = {{40, 30, 20, 10, {200, 150}},
                                       {80, 45, 100, 60, {400, 300}},
                                       {150, 20, 200, 130, {320, 240}},
                                       {60, 60, 300, 200, {500, 120}}};

double fraction_inside_chi2_95(const HonestyScene& scene, double noise_px,
                               const MarkerPoseOptions& options, std::mt19937_64& rng) {
  const Camera camera = distorted_camera();
  const Rigid3 truth =
      marker_pose(camera, scene.centre_px, camera.fx_px() * kHonestySideM / scene.side_px,
                  scene.tilt_deg, scene.tilt_axis_deg, scene.spin_deg);
  const int trials = 2000;
  int inside = 0;
  for (int trial = 0; trial < trials; ++trial) {
    const auto corners_px =
        with_noise(project_corners(camera, truth, kHonestySideM), noise_px, rng);
    const MarkerPose pose = solve_marker_pose(camera, corners_px, kHonestySideM, options);
    inside += mahalanobis2(pose, truth) <= 12.59;
  }
  return static_cast<double>(inside) / trials;
}

// At 0.3 px the 40 px marker (noise near 1 % of its side) is where the first-order covariance
// starts to understate the error: 92.0 % within 12.59 at this seed, the edge of the promise.
TEST(MarkerPoseCovariance, HonestWithTheTrueSigma) {
  auto rng = testing::test_rng();
  for (const double noise_px : {0.05, 0.2}) {
    MarkerPoseOptions options;
    options.corner_sigma_px = noise_px;
    options.sigma_from_residuals = false;
    for (const HonestyScene& scene : kHonestyScenes) {
      const double inside = fraction_inside_chi2_95(scene, noise_px, options, rng);
      std::printf("known sigma %.2f px, %.0f px marker tilted %.0f deg: %.1f %% within 12.59\n",
                  noise_px, scene.side_px, scene.tilt_deg, 100 * inside);
      EXPECT_GE(inside, 0.92);
      EXPECT_LE(inside, 0.98);
    }
  }
}

TEST(MarkerPoseCovariance, HonestWithTheDefaultFloorAndResiduals) {
  // Corner noise equal to the default floor: the residuals only ever raise sigma, which makes
  // the covariance a little conservative but keeps it within the promise.
  auto rng = testing::test_rng();
  const MarkerPoseOptions options;
  for (const HonestyScene& scene : kHonestyScenes) {
    const double inside = fraction_inside_chi2_95(scene, options.corner_sigma_px, options, rng);
    std::printf(
        "default options, noise 0.1 px, %.0f px marker tilted %.0f deg: %.1f %% within "
        "12.59\n",
        scene.side_px, scene.tilt_deg, 100 * inside);
    EXPECT_GE(inside, 0.92);
    EXPECT_LE(inside, 0.98);
  }
}

TEST(MarkerPoseCovariance, ResidualsAloneAreOverconfident) {
  // Why the floor: sigma from the 2 residual degrees of freedom alone makes the normalised
  // error F(6, 2)-distributed, about 65 % within the 95 % bound.
  auto rng = testing::test_rng();
  MarkerPoseOptions options;
  options.corner_sigma_px = 1e-9;
  for (const HonestyScene& scene : kHonestyScenes) {
    const double inside = fraction_inside_chi2_95(scene, 0.1, options, rng);
    std::printf("residual sigma only, noise 0.1 px, %.0f px marker: %.1f %% within 12.59\n",
                scene.side_px, 100 * inside);
    EXPECT_LT(inside, 0.8);
  }
}

TEST(MarkerPoseCovariance, NoisierCornersWidenTheSigma) {
  const Camera camera = distorted_camera();
  auto rng = testing::test_rng();
  const Rigid3 truth = marker_pose(camera, {320, 240}, 0.5, 35, 0, 0);
  double sum_sigma_px = 0;
  const int trials = 200;
  for (int trial = 0; trial < trials; ++trial) {
    const auto corners_px = with_noise(project_corners(camera, truth, kHonestySideM), 1.0, rng);
    sum_sigma_px += solve_marker_pose(camera, corners_px, kHonestySideM).corner_sigma_px;
  }
  EXPECT_GT(sum_sigma_px / trials, 0.5);
}

TEST(MarkerPoseCovariance, ReadableSigmasFollowTheCovariance) {
  const Camera camera = distorted_camera();
  const Rigid3 truth = marker_pose(camera, {322, 238}, 1.0, 30, 0, 0);
  const MarkerPose pose =
      solve_marker_pose(camera, project_corners(camera, truth, kHonestySideM), kHonestySideM);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(pose.sigma.translation_mm[i], 1e3 * std::sqrt(pose.covariance(3 + i, 3 + i)), 1e-9);
    EXPECT_NEAR(pose.sigma.rotation_deg[i], std::sqrt(pose.covariance(i, i)) / kDegToRad, 1e-9);
  }
  // On the optical axis the line of sight is z; depth is the worst-known direction at 1 m.
  EXPECT_NEAR(pose.sigma.along_ray_mm, pose.sigma.translation_mm.z(), 1e-3);
  EXPECT_GT(pose.sigma.translation_mm.z(), pose.sigma.translation_mm.x());
}

TEST(MarkerPose, RejectsBadInput) {
  const Camera camera = distorted_camera();
  const auto corners_px =
      project_corners(camera, marker_pose(camera, {320, 240}, 1, 20, 0, 0), 0.05);
  EXPECT_THROW(solve_marker_pose(camera, corners_px, 0), InvalidArgument);
  EXPECT_THROW(solve_marker_pose(camera, corners_px, -0.05), InvalidArgument);
  MarkerPoseOptions options;
  options.corner_sigma_px = 0;
  EXPECT_THROW(solve_marker_pose(camera, corners_px, 0.05, options), InvalidArgument);
  options = {};
  options.ambiguity_min_chi2 = -1;
  EXPECT_THROW(solve_marker_pose(camera, corners_px, 0.05, options), InvalidArgument);
  const std::array<Eigen::Vector2d, 4> collapsed = {corners_px[0], corners_px[0], corners_px[0],
                                                    corners_px[0]};
  EXPECT_THROW(solve_marker_pose(camera, collapsed, 0.05), InvalidArgument);
}

}  // namespace
}  // namespace waymark
