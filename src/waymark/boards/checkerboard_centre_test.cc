#include <waymark/boards/checkerboard_centre.h>

#include <gtest/gtest.h>

#include <waymark/core/error.h>
#include <waymark/core/rigid3.h>

namespace waymark {
namespace {

std::vector<Eigen::Vector2d> project_corners(const Camera& camera, const Checkerboard& board,
                                             const Rigid3& camera_from_board) {
  std::vector<Eigen::Vector2d> px;
  for (const auto& c : board.corners_in_board()) {
    px.push_back(*camera.project(camera_from_board * c));
  }
  return px;
}

TEST(CheckerboardCentre, DiagonalsGiveTheProjectedCentreUnderStrongTilt) {
  const Camera camera(600, 600, 320, 240, 640, 480);
  const Checkerboard board({9, 6}, 0.03);
  const Rigid3 camera_from_board =
      Rigid3::from_rpy_deg({180 + 55, 20, 10}, Eigen::Vector3d(0.02, 0.01, 0.5));
  const auto px = project_corners(camera, board, camera_from_board);
  const Eigen::Vector2d truth = *camera.project(camera_from_board.translation_m());
  const auto centre = checkerboard_centre_px(board.grid(), px);
  ASSERT_TRUE(centre.has_value());
  EXPECT_LT((*centre - truth).norm(), 1e-9);
  // The mean of the corners is off under this tilt: the test would notice a lazy centre.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : px) mean += p / static_cast<double>(px.size());
  EXPECT_GT((mean - truth).norm(), 1.0);
}

TEST(CheckerboardCentre, WithDistortionUsesTheCameraModel) {
  Distortion d;
  d.k1 = -0.3;
  d.k2 = 0.1;
  const Camera camera(500, 500, 320, 240, 640, 480, d);
  const Checkerboard board({8, 5}, 0.04);
  const Rigid3 camera_from_board =
      Rigid3::from_rpy_deg({180 + 40, -25, 30}, Eigen::Vector3d(0.1, 0.05, 0.6));
  const auto px = project_corners(camera, board, camera_from_board);
  const Eigen::Vector2d truth = *camera.project(camera_from_board.translation_m());
  EXPECT_LT((*checkerboard_centre_px(board.grid(), px, camera) - truth).norm(), 1e-6);
}

TEST(CheckerboardCentre, RejectsWrongCornerCount) {
  EXPECT_THROW(checkerboard_centre_px({9, 6}, std::vector<Eigen::Vector2d>(10)), InvalidArgument);
}

}  // namespace
}  // namespace waymark
