#include <waymark/boards/target_spec.h>

#include <string>

#include <gtest/gtest.h>

#include <waymark/core/error.h>

namespace waymark {
namespace {

TEST(BoardSpec, CharucoSpecGivesOpenCvsArguments) {
  const BoardSpec spec = parse_board_spec("charuco:5x7:40mm:20mm:aruco_6x6_250");
  const auto& board = std::get<CharucoBoardSpec>(spec);
  EXPECT_EQ(board.squares_x, 5);
  EXPECT_EQ(board.squares_y, 7);
  EXPECT_DOUBLE_EQ(board.square_m, 0.04);
  EXPECT_DOUBLE_EQ(board.marker_m, 0.02);
  EXPECT_EQ(board.family, "aruco_6x6_250");
  EXPECT_TRUE(is_board_spec("charuco:5x7:40mm:20mm:aruco_6x6_250"));
  EXPECT_FALSE(is_board_spec("checkerboard:9x6:25mm"));
}

TEST(BoardSpec, GridSpecGivesOpenCvsArguments) {
  const BoardSpec spec = parse_board_spec("grid:3x2:5cm:1cm:aruco_4x4_50");
  const auto& board = std::get<GridBoardSpec>(spec);
  EXPECT_EQ(board.markers_x, 3);
  EXPECT_EQ(board.markers_y, 2);
  EXPECT_DOUBLE_EQ(board.marker_m, 0.05);
  EXPECT_DOUBLE_EQ(board.gap_m, 0.01);
  EXPECT_EQ(board.family, "aruco_4x4_50");
}

std::string message_of(const std::string& text) {
  try {
    parse_board_spec(text);
  } catch (const InvalidArgument& e) {
    return e.what();
  }
  return "no error";
}

TEST(BoardSpec, BadSpecsSayWhatIsWrong) {
  EXPECT_NE(message_of("charuco:5x7:40:20mm:aruco_6x6_250").find("no unit"), std::string::npos);
  EXPECT_NE(message_of("charuco:1x7:40mm:20mm:aruco_6x6_250").find("at least 2x2"),
            std::string::npos);
  EXPECT_NE(message_of("charuco:5x7:40mm:40mm:aruco_6x6_250").find("smaller than square_m"),
            std::string::npos);
  EXPECT_NE(message_of("charuco:10x11:40mm:30mm:aruco_4x4_50").find("too few"), std::string::npos);
  EXPECT_NE(message_of("grid:8x8:40mm:10mm:aruco_4x4_50").find("too few"), std::string::npos);
  EXPECT_NE(message_of("grid:1x1:40mm:10mm:aruco_4x4_50").find("at least 2 markers"),
            std::string::npos);
  EXPECT_NE(message_of("charuco:5x7:40mm:aruco_6x6_250").find("not 5"), std::string::npos);
  // Sizes are bounded before anything is counted or drawn (100000^2 would overflow an int).
  EXPECT_NE(message_of("charuco:100000x100000:40mm:20mm:apriltag_52h13").find("at most 256"),
            std::string::npos);
  EXPECT_NE(message_of("grid:100000x100000:40mm:10mm:apriltag_52h13").find("at most 256"),
            std::string::npos);
  EXPECT_NE(message_of("charuco:5by7:40mm:20mm:aruco_6x6_250").find("COLSxROWS"),
            std::string::npos);
  // Every message names the text and the expected form.
  const std::string message = message_of("grid:2x2:40mm:0mm:aruco_4x4_50");
  EXPECT_NE(message.find("target 'grid:2x2:40mm:0mm:aruco_4x4_50'"), std::string::npos);
  EXPECT_NE(message.find("expected grid:COLSxROWS:MARKER:GAP:FAMILY"), std::string::npos);
  EXPECT_THROW(parse_board_spec("charuco:5x7:40mm:20mm:aruco_9x9_1"), InvalidArgument);
}

TEST(BoardGeometry, ChArUcoCornersAndMarkersFollowOpenCvsOrder) {
  CharucoBoardSpec board;  // 5x7 squares of 40 mm, markers 20 mm
  const std::vector<Eigen::Vector3d> corners = charuco_corners_in_board(board);
  ASSERT_EQ(corners.size(), 24u);
  // Corner 0 is the top-left inner corner; ids run along rows.
  EXPECT_TRUE(corners[0].isApprox(Eigen::Vector3d(-0.06, 0.10, 0)));
  EXPECT_TRUE(corners[1].isApprox(Eigen::Vector3d(-0.02, 0.10, 0)));
  EXPECT_TRUE(corners[4].isApprox(Eigen::Vector3d(-0.06, 0.06, 0)));
  const std::vector<MarkerCornersInBoard> markers = marker_corners_in_board(board);
  ASSERT_EQ(markers.size(), 17u);
  // Marker 0 in the second square of the top row, marker 2 first in the second row.
  EXPECT_TRUE(markers[0][0].isApprox(Eigen::Vector3d(-0.05, 0.13, 0)));
  EXPECT_EQ(charuco_marker_square(board, 2), Eigen::Vector2i(0, 1));
  EXPECT_EQ(charuco_marker_square(board, 16), Eigen::Vector2i(3, 6));
}

TEST(BoardGeometry, GridMarkersAreCentredRowByRow) {
  const GridBoardSpec board{2, 2, 0.04, 0.01, "aruco_4x4_50"};
  const std::vector<MarkerCornersInBoard> markers = marker_corners_in_board(board);
  ASSERT_EQ(markers.size(), 4u);
  EXPECT_TRUE(markers[0][0].isApprox(Eigen::Vector3d(-0.045, 0.045, 0)));
  EXPECT_TRUE(markers[1][1].isApprox(Eigen::Vector3d(0.045, 0.045, 0)));
  EXPECT_TRUE(markers[3][2].isApprox(Eigen::Vector3d(0.045, -0.045, 0)));
}

}  // namespace
}  // namespace waymark
