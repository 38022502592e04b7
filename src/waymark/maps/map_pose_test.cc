// The joint pose on rendered scenes of the example map (examples/maps/a4_six_markers.yaml: six
// 50 mm markers on an A4 sheet): error against the rendered truth, no flip where single markers
// flip, and a marker moved in the scene but not in the map rejected without dragging the pose.

#include <waymark/maps/map_pose.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include <waymark/core/image_view.h>
#include <waymark/core/units.h>
#include <waymark/detect/marker_detector.h>
#include <waymark/maps/marker_map_file.h>
#include <waymark/markers/test_rng_test.h>
#include <waymark/sim/renderer.h>
#include <waymark/sim/target_print_from_spec.h>

namespace waymark {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

const MarkerMap& example_map() {
  static const MarkerMap map =
      load_marker_map(WAYMARK_SOURCE_DIR "/examples/maps/a4_six_markers.yaml");
  return map;
}

Camera test_camera() {
  return Camera(560, 560, 319.5, 239.5, 640, 480, Distortion{-0.05, 0.01, 0, 0, 0, 0, 0, 0});
}

// The map's markers at camera_from_map; `moved` (a marker's id) is slid by `moved_by_in_map`
// in the scene only.
Scene map_scene(const Rigid3& camera_from_map, int moved = -1,
                const Eigen::Vector3d& moved_by_in_map = Eigen::Vector3d::Zero()) {
  Scene scene;
  scene.camera = test_camera();
  for (const MapMarker& m : example_map().markers()) {
    Rigid3 map_from_marker = m.map_from_marker;
    if (m.id == moved) {
      map_from_marker =
          Rigid3(map_from_marker.rotation(), map_from_marker.translation_m() + moved_by_in_map);
    }
    const std::string spec = "marker:" + std::string(m.family->name()) + ":" +
                             std::to_string(m.id) + ":" + format_length(m.side_m);
    scene.targets.push_back({"tag" + std::to_string(m.id), target_print_from_spec(spec),
                             camera_from_map * map_from_marker});
  }
  scene.background.kind = Background::Kind::kTexture;
  scene.background.grey = 120;
  scene.blur.gaussian_sigma_px = 0.5;
  scene.noise_sigma_grey = 2.0;
  return scene;
}

std::vector<MarkerDetection> detect(const Scene& scene, std::uint64_t seed) {
  const MarkerDetector detector;  // apriltag_36h11, the map's family
  return detector.detect(view_of(render(scene, seed).gray));
}

// The sheet facing the camera from `distance_m`, tilted by up to `max_tilt_deg` about its x and
// y axes, turned by up to `max_turn_deg` about its normal, shifted by up to `max_shift_m` in x
// and y.
Rigid3 random_view(std::mt19937_64& rng, double distance_m, double max_tilt_deg,
                   double max_turn_deg, double max_shift_m) {
  std::uniform_real_distribution<double> unit(-1, 1);
  const Rigid3 facing = Rigid3::from_rpy_deg({180, 0, 0}, {0, 0, 0});
  const Rigid3 tilt = Rigid3::from_rpy_deg(
      {max_tilt_deg * unit(rng), max_tilt_deg * unit(rng), max_turn_deg * unit(rng)}, {0, 0, 0});
  const Rigid3 rotation = facing * tilt;
  return Rigid3(rotation.rotation(),
                {max_shift_m * unit(rng), max_shift_m * unit(rng), distance_m});
}

struct PoseError {
  double translation_mm = 0;
  double rotation_deg = 0;
};

PoseError error_of(const Rigid3& estimate, const Rigid3& truth) {
  return {1e3 * (estimate.translation_m() - truth.translation_m()).norm(),
          kRadToDeg * rotation_angle_between_rad(estimate, truth)};
}

TEST(MapPose, TiltedViewsAtTheStudysDistanceMatchTheTruth) {
  std::mt19937_64 rng = testing::test_rng();
  double worst_mm = 0, worst_deg = 0;
  int within_chi2_95 = 0;
  for (int v = 0; v < 12; ++v) {
    const Rigid3 truth = random_view(rng, 0.42, 30, 10, 0.02);
    const std::vector<MarkerDetection> seen = detect(map_scene(truth), rng());
    const std::optional<MapPose> pose = solve_map_pose(test_camera(), example_map(), seen);
    ASSERT_TRUE(pose) << "view " << v;
    EXPECT_EQ(seen.size(), 6u) << "view " << v;
    EXPECT_EQ(pose->used.size(), seen.size()) << "view " << v;
    EXPECT_TRUE(pose->rejected.empty()) << "view " << v;
    EXPECT_FALSE(pose->ambiguous);
    EXPECT_LT(pose->reprojection_rms_px, 0.5);
    EXPECT_GT(pose->sigma.translation_mm.norm(), 0);
    const PoseError e = error_of(pose->camera_from_map, truth);
    worst_mm = std::max(worst_mm, e.translation_mm);
    worst_deg = std::max(worst_deg, e.rotation_deg);
    // The truth within the covariance's 95 % bound (chi-square, 6 dof): the default corner sigma,
    // 0.1 px, is above these renders' corner noise, so it should hold in nearly every view.
    const PoseVector e_vec = pose_error(pose->camera_from_map, truth);
    within_chi2_95 += e_vec.dot(pose->covariance.ldlt().solve(e_vec)) <= 12.59;
  }
  std::printf(
      "0.42 m, tilt up to 30 deg: worst error %.3f mm, %.4f deg; truth within the 95 %% "
      "bound in %d of 12 views\n",
      worst_mm, worst_deg, within_chi2_95);
  EXPECT_GE(within_chi2_95, 11);
  EXPECT_LT(worst_mm, 1.0);
  EXPECT_LT(worst_deg, 0.2);
}

// Small, far, nearly frontal views, where single 50 mm markers (16 to 25 px) flip: the joint pose
// never does.
TEST(MapPose, FarNearlyFrontalViewsNeverFlipWhereSingleMarkersDo) {
  std::mt19937_64 rng = testing::test_rng();
  std::uniform_real_distribution<double> distance_m(1.1, 1.7);
  int views = 0, single_markers = 0, single_flips = 0, joint_flips = 0;
  double worst_deg = 0;
  for (int v = 0; v < 60; ++v) {
    const Rigid3 truth = random_view(rng, distance_m(rng), 5, 180, 0.1);
    const std::vector<MarkerDetection> seen = detect(map_scene(truth), rng());
    const std::optional<MapPose> pose = solve_map_pose(test_camera(), example_map(), seen);
    if (!pose || pose->used.size() < 2) continue;
    ++views;
    for (const MarkerDetection& d : seen) {
      const MapMarker* m = example_map().find(*d.family, d.id);
      if (m == nullptr) continue;
      const Rigid3 marker_truth = truth * m->map_from_marker;
      const MarkerPose single = solve_marker_pose(test_camera(), d.corners_px, m->side_m);
      ++single_markers;
      single_flips +=
          rotation_angle_between_rad(single.best.camera_from_marker, marker_truth) >
          rotation_angle_between_rad(single.alternative.camera_from_marker, marker_truth);
    }
    // A flip turns the pose by degrees (the two solutions are mirrored about the line of sight);
    // the joint pose's own error at these distances is a tenth of a degree.
    const double e_deg = error_of(pose->camera_from_map, truth).rotation_deg;
    worst_deg = std::max(worst_deg, e_deg);
    joint_flips += e_deg > 1.0;
    EXPECT_TRUE(pose->rejected.empty()) << "view " << v;
  }
  std::printf(
      "%d views, %d single markers of which %d flipped; joint pose flips %d, worst "
      "rotation error %.3f deg\n",
      views, single_markers, single_flips, joint_flips, worst_deg);
  ASSERT_GE(views, 45);
  EXPECT_GT(single_flips, 0);  // the sweep does reach where single markers flip
  EXPECT_EQ(joint_flips, 0);
}

TEST(MapPose, MovedMarkerIsRejectedAndDoesNotDragThePose) {
  std::mt19937_64 rng = testing::test_rng();
  for (int v = 0; v < 6; ++v) {
    const Rigid3 truth = random_view(rng, 0.42, 20, 10, 0.02);
    const int moved = v;  // each marker once
    const Scene scene = map_scene(truth, moved, {0.01, -0.005, 0});
    const std::vector<MarkerDetection> seen = detect(scene, rng());
    const std::optional<MapPose> pose = solve_map_pose(test_camera(), example_map(), seen);
    ASSERT_TRUE(pose);
    ASSERT_EQ(pose->rejected.size(), 1u) << "view " << v;
    EXPECT_EQ(pose->rejected[0].marker->id, moved);
    EXPECT_GT(pose->rejected[0].reprojection_rms_px, 5);
    EXPECT_EQ(seen.size(), 6u) << "view " << v;
    EXPECT_EQ(pose->used.size(), seen.size() - 1) << "view " << v;
    const PoseError e = error_of(pose->camera_from_map, truth);
    EXPECT_LT(e.translation_mm, 1.0) << "view " << v;
    EXPECT_LT(e.rotation_deg, 0.2) << "view " << v;
    std::printf("marker %d moved 11 mm: rejected at %.1f px; pose error %.3f mm, %.4f deg\n", moved,
                pose->rejected[0].reprojection_rms_px, e.translation_mm, e.rotation_deg);
  }
}

TEST(MapPose, NoMapMarkerSeenIsNoPose) {
  EXPECT_FALSE(solve_map_pose(test_camera(), example_map(), {}));
  MarkerDetection other;
  other.family = &marker_family("aruco_4x4_50");
  other.id = 1;
  other.corners_px = {Eigen::Vector2d(10, 10), {20, 10}, {20, 20}, {10, 20}};
  EXPECT_FALSE(solve_map_pose(test_camera(), example_map(), {other}));
}

TEST(MapPose, OneMarkerAloneKeepsItsAmbiguity) {
  std::mt19937_64 rng = testing::test_rng();
  const Rigid3 truth = random_view(rng, 0.42, 5, 0, 0.0);
  std::vector<MarkerDetection> seen = detect(map_scene(truth), rng());
  ASSERT_FALSE(seen.empty());
  seen.resize(1);
  const std::optional<MapPose> pose = solve_map_pose(test_camera(), example_map(), seen);
  ASSERT_TRUE(pose);
  const MapMarker* m = example_map().find(*seen[0].family, seen[0].id);
  const MarkerPose single = solve_marker_pose(test_camera(), seen[0].corners_px, m->side_m);
  EXPECT_EQ(pose->ambiguous, single.ambiguous);
  EXPECT_LT(error_of(pose->camera_from_map * m->map_from_marker, single.best.camera_from_marker)
                .translation_mm,
            1e-3);
}

TEST(MapPoseOptions, RefusesBadThresholds) {
  MapPoseOptions options;
  options.inlier_rms_px = 20;
  EXPECT_THROW(options.validate(), InvalidArgument);
  options = {};
  options.candidate_rms_px = 0;
  EXPECT_THROW(options.validate(), InvalidArgument);
}

}  // namespace
}  // namespace waymark
