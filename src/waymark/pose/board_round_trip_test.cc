// The joint pose of partly visible ChArUco and grid boards on the shared synthetic generator
// (sim/charuco_views.h, cut to part of the image), against the truth.

#include <waymark/pose/board_pose.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include <waymark/boards/partial_charuco_view_test.h>
#include <waymark/core/error.h>
#include <waymark/core/image_view.h>
#include <waymark/markers/test_rng_test.h>

namespace waymark {
namespace {

double rotation_error_deg(const Rigid3& a, const Rigid3& b) {
  return a.rotation().angularDistance(b.rotation()) * 180 / std::numbers::pi;
}

testing::PartialCharucoView left_part(CharucoViewSpec::Conditions conditions, std::uint64_t seed) {
  CharucoViewSpec spec;
  spec.conditions = conditions;
  return testing::partial_charuco_view(spec, 0.75, seed,
                                       cv::Rect(0, 0, spec.width_px * 3 / 5, spec.height_px));
}

TEST(BoardPose, PartialChArUcoBoardsGiveTheTruePose) {
  std::mt19937_64 rng = testing::test_rng();
  for (const auto conditions :
       {CharucoViewSpec::Conditions::kClean, CharucoViewSpec::Conditions::kPhone}) {
    int eligible = 0;  // views with at least 8 corners in view
    int solved = 0;
    for (int v = 0; v < 12; ++v) {
      const testing::PartialCharucoView view = left_part(conditions, rng());
      const BoardDetector detector(view.board);
      const std::optional<BoardPose> pose =
          solve_board_pose(view.camera, detector.detect(view_of(view.gray)));
      if (std::count_if(view.corners_px.begin(), view.corners_px.end(),
                        [](const auto& c) { return c.has_value(); }) >= 8) {
        ++eligible;
      }
      if (!pose) continue;
      ++solved;
      const Rigid3& solved_pose = pose->pose.camera_from_target;
      const double distance_m = view.camera_from_board.translation_m().norm();
      EXPECT_LT((solved_pose.translation_m() - view.camera_from_board.translation_m()).norm(),
                0.01 * distance_m)
          << "view " << v;
      // Part of a board 150..250 px wide, its markers 18..30 px.
      EXPECT_LT(rotation_error_deg(solved_pose, view.camera_from_board), 2.0) << "view " << v;
      EXPECT_TRUE(pose->rejected_marker_ids.empty()) << "view " << v;
      EXPECT_LT(pose->pose.reprojection_rms_px, 0.5);
    }
    EXPECT_GE(solved, eligible) << "conditions " << static_cast<int>(conditions);
  }
}

TEST(BoardPose, AMarkerThatDisagreesIsRejected) {
  const testing::PartialCharucoView view =
      left_part(CharucoViewSpec::Conditions::kClean, testing::test_rng()());
  const BoardDetector detector(view.board);
  BoardDetection detection = detector.detect(view_of(view.gray));
  ASSERT_GE(detection.markers.size(), 4u);
  const std::optional<BoardPose> clean = solve_board_pose(view.camera, detection);
  ASSERT_TRUE(clean.has_value());
  // One marker's corners pulled 8 px, as a reflection or a cover would, and a point it alone
  // supports pulled with it.
  BoardMarker& moved = detection.markers[1];
  for (Eigen::Vector2d& corner : moved.detection.corners_px) corner += Eigen::Vector2d(8, 0);
  for (BoardPoint& point : detection.points) {
    if (point.marker_ids[0] == moved.detection.id && point.marker_ids[1] < 0) {
      point.px += Eigen::Vector2d(8, 0);
    }
  }
  const std::optional<BoardPose> pose = solve_board_pose(view.camera, detection);
  ASSERT_TRUE(pose.has_value());
  EXPECT_EQ(pose->rejected_marker_ids, std::vector<int>{moved.detection.id});
  EXPECT_EQ(pose->used_marker_ids.size() + 1, detection.markers.size());
  EXPECT_LT((pose->pose.camera_from_target.translation_m() -
             clean->pose.camera_from_target.translation_m())
                .norm(),
            1e-3);
}

TEST(BoardPose, GridBoardPoseFromItsMarkersCorners) {
  // The ChArUco view's markers 0..1 sit in one row two squares apart: a 2x1 grid board of
  // markers 0.75 of the square with a gap of 1.25 squares.
  const testing::PartialCharucoView view = testing::partial_charuco_view(
      CharucoViewSpec{}, 0.75, testing::test_rng()(), cv::Rect(0, 0, 640, 480));
  const double square_m = view.board.square_m;
  const GridBoardSpec grid{2, 1, 0.75 * square_m, 1.25 * square_m, view.board.family};
  const BoardDetection detection = BoardDetector(grid).detect(view_of(view.gray));
  ASSERT_EQ(detection.points.size(), 8u);
  const std::optional<BoardPose> pose = solve_board_pose(view.camera, detection);
  ASSERT_TRUE(pose.has_value());
  EXPECT_EQ(pose->points_used, 8);
  // The grid's centre is the ChArUco board's top row's centre, 3 squares above its own.
  const Eigen::Vector3d grid_centre_in_camera =
      view.camera_from_board * Eigen::Vector3d(0, 3 * square_m, 0);
  EXPECT_LT((pose->pose.camera_from_target.translation_m() - grid_centre_in_camera).norm(),
            0.02 * grid_centre_in_camera.norm());
}

TEST(BoardPose, TooFewPointsIsNoPose) {
  const testing::PartialCharucoView view =
      left_part(CharucoViewSpec::Conditions::kClean, testing::test_rng()());
  BoardDetection detection = BoardDetector(view.board).detect(view_of(view.gray));
  detection.points.resize(3);
  EXPECT_FALSE(solve_board_pose(view.camera, detection).has_value());
  BoardPoseOptions bad;
  bad.max_marker_error_px = 0;
  EXPECT_THROW(solve_board_pose(view.camera, detection, bad), InvalidArgument);
}

}  // namespace
}  // namespace waymark
