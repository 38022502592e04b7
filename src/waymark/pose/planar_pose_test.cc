#include <waymark/pose/planar_pose.h>

#include <random>

#include <gtest/gtest.h>

#include <waymark/core/error.h>

namespace waymark {
namespace {

std::vector<Eigen::Vector3d> grid_points(int cols, int rows, double step_m) {
  std::vector<Eigen::Vector3d> points;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      points.emplace_back((c - 0.5 * (cols - 1)) * step_m, (0.5 * (rows - 1) - r) * step_m, 0);
    }
  }
  return points;
}

std::vector<Eigen::Vector2d> project_all(const Camera& camera, const Rigid3& camera_from_target,
                                         const std::vector<Eigen::Vector3d>& points) {
  std::vector<Eigen::Vector2d> px;
  for (const auto& p : points) px.push_back(*camera.project(camera_from_target * p));
  return px;
}

Camera test_camera() {
  Distortion d;
  d.k1 = -0.2;
  d.k2 = 0.05;
  return Camera(700, 700, 320, 240, 640, 480, d);
}

TEST(PlanarPose, RecoversExactPoseFromExactProjections) {
  const Camera camera = test_camera();
  const auto points = grid_points(9, 6, 0.025);
  for (const Eigen::Vector3d& rpy :
       {Eigen::Vector3d(180, 0, 0), Eigen::Vector3d(150, 30, 20), Eigen::Vector3d(200, -45, -70)}) {
    const Rigid3 truth = Rigid3::from_rpy_deg(rpy, Eigen::Vector3d(0.05, -0.02, 0.6));
    const PlanarPose pose = solve_planar_pose(camera, points, project_all(camera, truth, points));
    EXPECT_LT(rotation_angle_between_rad(pose.camera_from_target, truth), 1e-7);
    EXPECT_LT((pose.camera_from_target.translation_m() - truth.translation_m()).norm(), 1e-8);
    EXPECT_LT(pose.reprojection_rms_px, 1e-6);
  }
}

TEST(PlanarPose, NoisyProjectionsGiveRmsNearTheNoise) {
  const Camera camera = test_camera();
  const auto points = grid_points(9, 6, 0.025);
  const Rigid3 truth = Rigid3::from_rpy_deg({160, 20, 5}, Eigen::Vector3d(0, 0, 0.8));
  auto px = project_all(camera, truth, points);
  std::mt19937 rng(31);
  std::normal_distribution<double> noise(0, 0.2);
  for (auto& p : px) p += Eigen::Vector2d(noise(rng), noise(rng));
  const PlanarPose pose = solve_planar_pose(camera, points, px);
  // Fitting 6 parameters to 108 noisy coordinates leaves an RMS a little below sigma*sqrt(2).
  EXPECT_GT(pose.reprojection_rms_px, 0.2);
  EXPECT_LT(pose.reprojection_rms_px, 0.3);
  EXPECT_LT((pose.camera_from_target.translation_m() - truth.translation_m()).norm(), 0.005);
  EXPECT_LE(pose.ambiguity_ratio(), 1.0);
}

TEST(PlanarPose, SmallFarTargetIsFlaggedAmbiguous) {
  // Four points of a 2 cm square at 3 m, slightly tilted, with 0.3 px of noise: the two
  // solutions of the planar ambiguity differ a lot and explain the image about equally well.
  const Camera camera(600, 600, 320, 240, 640, 480);
  const auto points = grid_points(2, 2, 0.02);
  const Rigid3 truth = Rigid3::from_rpy_deg({180, 15, 0}, Eigen::Vector3d(0, 0, 3));
  auto px = project_all(camera, truth, points);
  std::mt19937 rng(32);
  std::normal_distribution<double> noise(0, 0.3);
  for (auto& p : px) p += Eigen::Vector2d(noise(rng), noise(rng));
  const PlanarPose pose = solve_planar_pose(camera, points, px);
  EXPECT_GT(
      rotation_angle_between_rad(pose.camera_from_target, pose.alternative_camera_from_target),
      0.2);
  EXPECT_GT(pose.ambiguity_ratio(), 0.5);
}

TEST(PlanarPose, RefinesBothSolutions) {
  // Refining the alternative from its own closed-form start lowers its error too, and keeps it
  // in its own minimum, mirrored about the line of sight, not in the best's.
  const Camera camera = test_camera();
  const auto points = grid_points(2, 2, 0.03);
  const Rigid3 truth = Rigid3::from_rpy_deg({170, 8, 30}, Eigen::Vector3d(0.05, 0, 1.5));
  auto px = project_all(camera, truth, points);
  std::mt19937 rng(33);
  std::normal_distribution<double> noise(0, 0.1);
  for (auto& p : px) p += Eigen::Vector2d(noise(rng), noise(rng));
  PlanarPoseOptions closed_form;
  closed_form.refine = false;
  const PlanarPose start = solve_planar_pose(camera, points, px, closed_form);
  const PlanarPose refined = solve_planar_pose(camera, points, px);
  EXPECT_FALSE(start.alternative_refined);
  EXPECT_TRUE(refined.alternative_refined);
  EXPECT_LE(refined.reprojection_rms_px, refined.alternative_reprojection_rms_px);
  EXPECT_LE(std::max(refined.reprojection_rms_px, refined.alternative_reprojection_rms_px),
            std::max(start.reprojection_rms_px, start.alternative_reprojection_rms_px));
  EXPECT_GT(rotation_angle_between_rad(refined.camera_from_target,
                                       refined.alternative_camera_from_target),
            0.1);
}

TEST(PlanarPose, RejectsBadInput) {
  const Camera camera = test_camera();
  const auto points = grid_points(3, 3, 0.02);
  std::vector<Eigen::Vector2d> px(points.size(), Eigen::Vector2d(10, 10));
  EXPECT_THROW(solve_planar_pose(camera, points, {px.begin(), px.begin() + 5}), InvalidArgument);
  EXPECT_THROW(
      solve_planar_pose(camera, {points.begin(), points.begin() + 3}, {px.begin(), px.begin() + 3}),
      InvalidArgument);
  auto lifted = points;
  lifted[4].z() = 0.01;
  EXPECT_THROW(solve_planar_pose(camera, lifted, px), InvalidArgument);
}

}  // namespace
}  // namespace waymark
