#pragma once
// Targets as a person writes them on the command line and in scene files:
//   checkerboard:COLSxROWS:SQUARE    e.g. checkerboard:9x6:25mm  (inner corners, square side)
//   charuco:COLSxROWS:SQUARE:MARKER:FAMILY   e.g. charuco:5x7:40mm:20mm:aruco_6x6_250
//       (squares, as OpenCV's CharucoBoard::create(squaresX, squaresY, ...), square and marker
//       side)
//   grid:COLSxROWS:MARKER:GAP:FAMILY         e.g. grid:5x7:40mm:10mm:aruco_6x6_250
//       (markers, as OpenCV's GridBoard::create(markersX, markersY, markerLength,
//       markerSeparation, ...))
// Every length carries its unit (core/units.h). The boards' layouts: boards/marker_board.h.

#include <string_view>

#include <waymark/boards/checkerboard.h>
#include <waymark/boards/marker_board.h>

namespace waymark {

// Throws InvalidArgument with the expected form when the text is not a checkerboard spec.
Checkerboard parse_checkerboard_spec(std::string_view text);

// True when the text names a board of markers (starts with charuco: or grid:).
bool is_board_spec(std::string_view text);

// Throws InvalidArgument naming the text, what is wrong (a length without its unit, too few
// squares, a marker not smaller than its square, an unknown family or one with too few ids) and
// the expected form.
BoardSpec parse_board_spec(std::string_view text);

}  // namespace waymark
