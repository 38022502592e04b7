#pragma once
// What a calibration is made from: a checkerboard, whose every inner corner each view must
// show, or a ChArUco board, whose views may show any part of it (its markers name the corners
// that are seen).

#include <string>
#include <string_view>
#include <variant>

#include <waymark/boards/charuco_print.h>
#include <waymark/boards/checkerboard.h>

namespace waymark {

using CalibrationTarget = std::variant<Checkerboard, CharucoBoardSpec>;

// For messages: "complete checkerboard of 9x6 inner corners (10x7 squares)", "ChArUco board of
// 5x7 squares (aruco_6x6_250)".
std::string describe(const CalibrationTarget& target);

// checkerboard:COLSxROWS:SQUARE or charuco:COLSxROWS:SQUARE:MARKER:FAMILY
// (boards/target_spec.h). Throws InvalidArgument naming the text and the problem, and for a grid
// board (its markers' corners are not calibration points here: use a ChArUco board).
CalibrationTarget parse_calibration_target(std::string_view text);

}  // namespace waymark
