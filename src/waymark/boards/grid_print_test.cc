#include <waymark/boards/grid_print.h>

#include <gtest/gtest.h>

#include <waymark/core/error.h>

namespace waymark {
namespace {

// The print's keypoints are the spec's marker corners (marker_corners_in_board), to within half a
// print pixel of the gap's rounding, and the markers' ink lies under them.
TEST(GridPrint, KeypointsAreTheLayoutsMarkerCorners) {
  const GridBoardSpec board{3, 2, 0.05, 0.0675, "apriltag_36h11"};
  const TargetPrint print = print_grid_board(board);
  const std::vector<MarkerCornersInBoard> layout = marker_corners_in_board(board);
  ASSERT_EQ(print.keypoints_in_target.size(), 4 * layout.size());
  const double half_px_m = 0.5 * print.metres_per_pixel;
  for (std::size_t m = 0; m < layout.size(); ++m) {
    for (std::size_t k = 0; k < 4; ++k) {
      const Eigen::Vector3d& printed = print.keypoints_in_target[4 * m + k];
      EXPECT_LT((printed - layout[m][k]).norm(), 1.5 * half_px_m)
          << "marker " << m << " corner " << k;
      // apriltag_36h11's outer cells are black: the pixel just inside the corner is ink.
      const Eigen::Vector3d inward =
          0.25 * (layout[m][0] + layout[m][1] + layout[m][2] + layout[m][3]);
      const Eigen::Vector3d inside = printed + (inward - printed).normalized() * 2 * half_px_m;
      const int col =
          static_cast<int>((inside.x() - print.top_left_in_target_m.x()) / print.metres_per_pixel);
      const int row =
          static_cast<int>((print.top_left_in_target_m.y() - inside.y()) / print.metres_per_pixel);
      EXPECT_EQ(print.gray.at<std::uint8_t>(row, col), 0) << "marker " << m << " corner " << k;
    }
  }
  // Symmetric margins: the board's centre is the print's.
  EXPECT_NEAR(print.top_left_in_target_m.x() + 0.5 * print.width_m(), 0, 1e-12);
  EXPECT_NEAR(print.top_left_in_target_m.y() - 0.5 * print.height_m(), 0, 1e-12);
}

TEST(GridPrint, BadArgumentsThrow) {
  const GridBoardSpec board{3, 2, 0.05, 0.0675, "apriltag_36h11"};
  EXPECT_THROW(print_grid_board(board, 0), InvalidArgument);
  EXPECT_THROW(print_grid_board(board, 6, -1), InvalidArgument);
  EXPECT_THROW(print_grid_board({3, 2, 0.0001, 10, "apriltag_36h11"}), InvalidArgument);
}

}  // namespace
}  // namespace waymark
