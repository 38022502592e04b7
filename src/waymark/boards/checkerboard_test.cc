#include <waymark/boards/checkerboard.h>

#include <gtest/gtest.h>

#include <waymark/boards/target_spec.h>
#include <waymark/core/error.h>

namespace waymark {
namespace {

TEST(Checkerboard, OriginIsTheCentreAndOrderIsRowByRowFromTopLeft) {
  const Checkerboard board({9, 6}, 0.025);
  const auto corners = board.corners_in_board();
  ASSERT_EQ(corners.size(), 54u);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& c : corners) sum += c;
  EXPECT_LT(sum.norm(), 1e-12);
  EXPECT_LT(corners[0].x(), corners[1].x());  // x grows to the right along a row
  EXPECT_GT(corners[0].y(), corners[9].y());  // the next row is lower (y is up)
  EXPECT_NEAR(corners[1].x() - corners[0].x(), 0.025, 1e-15);
}

TEST(Checkerboard, OrientationUniqueOnlyForOddByEvenSquares) {
  EXPECT_TRUE((CheckerboardGrid{9, 6}.orientation_unique()));   // 10x7 squares
  EXPECT_FALSE((CheckerboardGrid{9, 9}.orientation_unique()));  // 10x10
  EXPECT_FALSE((CheckerboardGrid{8, 6}.orientation_unique()));  // 9x7
}

TEST(Checkerboard, PrintHasBlackTopLeftSquareAndKeypointsOnSquareCorners) {
  const Checkerboard board({4, 3}, 0.01);
  const TargetPrint print = board.print(10, 1.0);
  EXPECT_EQ(print.gray.cols, 7 * 10);
  EXPECT_EQ(print.gray.rows, 6 * 10);
  EXPECT_EQ(print.gray.at<uchar>(0, 0), 255);    // quiet zone
  EXPECT_EQ(print.gray.at<uchar>(15, 15), 0);    // top-left square
  EXPECT_EQ(print.gray.at<uchar>(15, 25), 255);  // its right neighbour
  // The first inner corner sits 2 squares (margin + one square) from the image's top-left edge.
  const Eigen::Vector3d c = print.keypoints_in_target[0];
  EXPECT_NEAR(c.x() - print.top_left_in_target_m.x(), 0.02, 1e-12);
  EXPECT_NEAR(print.top_left_in_target_m.y() - c.y(), 0.02, 1e-12);
}

TEST(CheckerboardSpec, ParsesAndRejects) {
  const Checkerboard board = parse_checkerboard_spec("checkerboard:9x6:25mm");
  EXPECT_EQ(board.grid().cols, 9);
  EXPECT_EQ(board.grid().rows, 6);
  EXPECT_DOUBLE_EQ(board.square_m(), 0.025);
  EXPECT_THROW(parse_checkerboard_spec("checkerboard:9x6:25"), InvalidArgument);
  EXPECT_THROW(parse_checkerboard_spec("checkerboard:1x6:25mm"), InvalidArgument);
  EXPECT_THROW(parse_checkerboard_spec("checkerboard:9by6:25mm"), InvalidArgument);
  EXPECT_THROW(parse_checkerboard_spec("marker:9x6:25mm"), InvalidArgument);
  EXPECT_THROW(parse_checkerboard_spec("checkerboard:9x6"), InvalidArgument);
  // A typo's size is refused, not allocated.
  EXPECT_NO_THROW(parse_checkerboard_spec("checkerboard:256x256:5mm"));
  EXPECT_THROW(parse_checkerboard_spec("checkerboard:257x6:5mm"), InvalidArgument);
  EXPECT_THROW(parse_checkerboard_spec("checkerboard:100000x100000:25mm"), InvalidArgument);
}

}  // namespace
}  // namespace waymark
