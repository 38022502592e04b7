#pragma once
// The printable image of one marker (core/target_print.h), in the marker frame of
// marker_geometry.h.

#include <waymark/core/target_print.h>
#include <waymark/markers/family.h>

namespace waymark {

// White paper around the printed square, in cells, when the caller does not choose.
//
// One cell for every family. ArUco and classic AprilTag are found by the dark border's outer
// edge, which needs light paper outside it; one cell is what AprilTag's own images carry (the
// white ring of total_width). Reversed-border families (apriltag_41h12, _52h13, _circle*,
// _custom48h12) are found by the light square inside their black ring, which lies within the
// printed square, so they would be found without a quiet zone; the white cell keeps a dark or
// busy background from bleeding into the outer data ring under blur, and shows where the printed
// square ends, which is what a person measures as the marker size. Use more on cluttered
// backgrounds or for detectors that need it (OpenCV recommends more than one cell).
constexpr double kDefaultQuietZoneCells = 1.0;

// Renders marker `id` of `family`: the printed square of side `side_m` metres, each cell
// `px_per_cell` x `px_per_cell` pixels (1 gives one pixel per cell), inside a white quiet zone of
// `quiet_zone_cells` cells on every side (rounded to whole pixels). Cells follow the dictionaries'
// rendering rule (MarkerFamily::is_white). The placement puts the marker frame's origin at the
// centre of the printed square; the keypoints are the printed square's corners, top-left,
// top-right, bottom-right, bottom-left as printed (marker_corners_in_marker). Throws
// InvalidArgument for an id out of range, px_per_cell < 1, a negative quiet zone or a side that is
// not positive.
TargetPrint print_marker(const MarkerFamily& family, int id, double side_m, int px_per_cell,
                         double quiet_zone_cells = kDefaultQuietZoneCells);

}  // namespace waymark
