#include <waymark/calib/calibration_target.h>

#include <utility>

#include <waymark/boards/target_spec.h>
#include <waymark/core/error.h>

namespace waymark {

std::string describe(const CalibrationTarget& target) {
  if (const auto* board = std::get_if<Checkerboard>(&target)) {
    return "complete checkerboard of " + board->grid().describe();
  }
  const CharucoBoardSpec& board = std::get<CharucoBoardSpec>(target);
  return "ChArUco board of " + std::to_string(board.squares_x) + "x" +
         std::to_string(board.squares_y) + " squares (" + board.family + ")";
}

CalibrationTarget parse_calibration_target(std::string_view text) {
  if (!is_board_spec(text)) return parse_checkerboard_spec(text);
  BoardSpec board = parse_board_spec(text);
  if (auto* charuco = std::get_if<CharucoBoardSpec>(&board)) return std::move(*charuco);
  throw InvalidArgument("target '" + std::string(text) +
                        "': a grid board cannot be calibrated from; use a checkerboard "
                        "(checkerboard:9x6:25mm) or a ChArUco board "
                        "(charuco:5x7:40mm:30mm:aruco_6x6_250)");
}

}  // namespace waymark
