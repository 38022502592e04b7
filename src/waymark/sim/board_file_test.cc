#include <waymark/sim/board_file.h>

#include <string>

#include <gtest/gtest.h>

#include <waymark/boards/target_spec.h>
#include <waymark/core/error.h>

namespace waymark {
namespace {

const std::string kExamples = WAYMARK_SOURCE_DIR "/examples/boards/";

void expect_same_board(const BoardSpec& a, const BoardSpec& b) {
  ASSERT_EQ(a.index(), b.index());
  if (const auto* ca = std::get_if<CharucoBoardSpec>(&a)) {
    const auto& cb = std::get<CharucoBoardSpec>(b);
    EXPECT_EQ(ca->squares_x, cb.squares_x);
    EXPECT_EQ(ca->squares_y, cb.squares_y);
    EXPECT_NEAR(ca->square_m, cb.square_m, 1e-12);
    EXPECT_NEAR(ca->marker_m, cb.marker_m, 1e-12);
    EXPECT_EQ(ca->family, cb.family);
    return;
  }
  const auto& ga = std::get<GridBoardSpec>(a);
  const auto& gb = std::get<GridBoardSpec>(b);
  EXPECT_EQ(ga.markers_x, gb.markers_x);
  EXPECT_EQ(ga.markers_y, gb.markers_y);
  EXPECT_NEAR(ga.marker_m, gb.marker_m, 1e-12);
  EXPECT_NEAR(ga.gap_m, gb.gap_m, 1e-12);
  EXPECT_EQ(ga.family, gb.family);
}

// The examples are the boards their comments name, and each board's spec string parses back to
// it.
TEST(BoardFile, ExamplesAreTheBoardsOfTheirSpecs) {
  const BoardSpec grid = load_board_file(kExamples + "a4_grid.yaml");
  expect_same_board(grid, parse_board_spec("grid:3x2:50mm:20mm:apriltag_36h11"));
  EXPECT_EQ(board_spec_text(grid), "grid:3x2:50mm:20mm:apriltag_36h11");
  const BoardSpec charuco = load_board_file(kExamples + "charuco_5x7.yaml");
  expect_same_board(charuco, parse_board_spec("charuco:5x7:40mm:20mm:aruco_6x6_250"));
  EXPECT_EQ(board_spec_text(charuco), "charuco:5x7:40mm:20mm:aruco_6x6_250");
  for (const BoardSpec& board : {grid, charuco}) {
    expect_same_board(parse_board_spec(board_spec_text(board)), board);
  }
  EXPECT_TRUE(is_board_file(kExamples + "a4_grid.yaml"));
  EXPECT_FALSE(is_board_file(WAYMARK_SOURCE_DIR "/examples/maps/a4_six_markers.yaml"));
  EXPECT_FALSE(is_board_file(kExamples + "no_such_file.yaml"));
}

TEST(BoardFile, YamlTargetsAreNamedByTheirExtension) {
  EXPECT_TRUE(is_yaml_target("boards/a.yaml"));
  EXPECT_TRUE(is_yaml_target("A.YML"));
  EXPECT_FALSE(is_yaml_target("grid:3x2:50mm:20mm:apriltag_36h11"));
}

// The message of a bad file, which must name the file, the line and the problem.
std::string error_of(const std::string& yaml) {
  try {
    parse_board_yaml(yaml, "b.yaml");
  } catch (const FormatError& e) {
    return e.what();
  }
  return "no error";
}

TEST(BoardFile, BadFilesSayWhatAndWhere) {
  const std::string grid_head = "type: grid\ncols: 3\nrows: 2\n";
  EXPECT_EQ(error_of(grid_head + "marker_m: 0.05\nfamily: apriltag_36h11\n"),
            "b.yaml:1: gap_m: missing; this field is required");
  EXPECT_EQ(error_of("type: hexagon\ncols: 3\n"),
            "b.yaml:1: type: 'hexagon' is no board type; expected charuco or grid");
  EXPECT_EQ(error_of(grid_head + "marker_m: 50mm\ngap_m: 0.02\nfamily: apriltag_36h11\n"),
            "b.yaml:4: marker_m: '50mm' is not a number; lengths in board files are in metres "
            "without a unit (0.04, not 40mm)");
  // A field of the other type is unknown here.
  EXPECT_NE(error_of(grid_head + "square_m: 0.04\nmarker_m: 0.05\ngap_m: 0.02\nfamily: "
                                 "apriltag_36h11\n")
                .find("b.yaml:4: square_m: unknown field"),
            std::string::npos);
  EXPECT_EQ(error_of(grid_head + "marker_m: 0.05\ngap_m: -0.02\nfamily: apriltag_36h11\n"),
            "b.yaml:5: gap_m: must be a positive length in metres");
  EXPECT_EQ(error_of("type: grid\ncols: 1.5\n"), "b.yaml:2: cols: expected a whole number");
  // What the board's own check refuses, at the line of its type.
  EXPECT_NE(error_of("type: charuco\ncols: 5\nrows: 7\nsquare_m: 0.02\nmarker_m: 0.04\n"
                     "family: aruco_6x6_250\n")
                .find("b.yaml:1: type: charuco board: marker_m must be positive and smaller"),
            std::string::npos);
  EXPECT_NE(error_of(grid_head + "marker_m: 0.05\ngap_m: 0.02\nfamily: aruco_9x9\n")
                .find("b.yaml:1: type: "),
            std::string::npos);
  EXPECT_NE(error_of("- a list\n").find("b.yaml:1: expected a board"), std::string::npos);
  EXPECT_NE(error_of("type: [grid\n").find("b.yaml:"), std::string::npos);
  EXPECT_THROW(load_board_file(kExamples + "no_such_file.yaml"), IoError);
}

}  // namespace
}  // namespace waymark
