#include <waymark/sim/target_print_from_spec.h>

#include <string>

#include <waymark/boards/charuco_print.h>
#include <waymark/boards/grid_print.h>
#include <waymark/boards/target_spec.h>
#include <waymark/core/error.h>
#include <waymark/markers/marker_print.h>
#include <waymark/markers/marker_spec.h>

namespace waymark {

TargetPrint board_print(const BoardSpec& board) {
  if (const auto* charuco = std::get_if<CharucoBoardSpec>(&board)) {
    return print_charuco_board(*charuco);
  }
  return print_grid_board(std::get<GridBoardSpec>(board));
}

TargetPrint target_print_from_spec(std::string_view spec) {
  if (spec.starts_with("checkerboard:")) {
    return parse_checkerboard_spec(spec).print(kCheckerboardPrintPxPerSquare);
  }
  if (spec.starts_with("marker:")) {
    const MarkerSpec marker = parse_marker_spec(spec);
    return print_marker(*marker.family, marker.id, marker.side_m, kMarkerPrintPxPerCell);
  }
  if (is_board_spec(spec)) return board_print(parse_board_spec(spec));
  throw InvalidArgument(
      "unknown target '" + std::string(spec) +
      "'; known targets: checkerboard:COLSxROWS:SQUARE (e.g. "
      "checkerboard:9x6:25mm), marker:FAMILY:ID:SIDE (e.g. "
      "marker:apriltag_36h11:0:80mm), charuco:COLSxROWS:SQUARE:MARKER:FAMILY "
      "(e.g. charuco:5x7:40mm:20mm:aruco_6x6_250), "
      "grid:COLSxROWS:MARKER:GAP:FAMILY (e.g. grid:3x2:50mm:67.5mm:apriltag_36h11)");
}

}  // namespace waymark
