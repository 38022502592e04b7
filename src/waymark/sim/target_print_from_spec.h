#pragma once
// The one place that turns a target spec string (as scene files and the CLI write them) into
// the printable image the renderer textures a plane with. Marker and board specs are added
// here as their modules arrive; everything downstream only sees TargetPrint.

#include <string_view>

#include <waymark/boards/marker_board.h>
#include <waymark/core/target_print.h>

namespace waymark {

// Print pixels per checkerboard square. Nearest-neighbour texturing keeps square edges exact at
// any resolution, so this only needs to be a whole number of pixels per square.
inline constexpr int kCheckerboardPrintPxPerSquare = 8;

// Print pixels per marker cell, for the same reason.
inline constexpr int kMarkerPrintPxPerCell = 4;

// "checkerboard:9x6:25mm" -> the board with a one-square white quiet zone on every side, its
// inner corners as keypoints (boards/checkerboard.h gives their order).
// "marker:apriltag_36h11:7:80mm" -> the marker with its quiet zone, the printed square's corners
// as keypoints (markers/marker_print.h).
// "charuco:5x7:40mm:20mm:aruco_6x6_250" -> the board with half a square of white paper around it,
// every marker's corners as keypoints (boards/charuco_print.h).
// "grid:3x2:50mm:67.5mm:apriltag_36h11" -> the board with a gap of white paper around it, every
// marker's corners as keypoints (boards/grid_print.h). Throws InvalidArgument
// naming the spec and the forms accepted when the text is no known target.
TargetPrint target_print_from_spec(std::string_view spec);

// A board of markers' print, as target_print_from_spec gives it for the board's spec. Throws
// InvalidArgument for a bad spec.
TargetPrint board_print(const BoardSpec& board);

}  // namespace waymark
