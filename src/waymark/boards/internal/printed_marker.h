#pragma once
// What the prints of boards of markers (charuco_print.h, grid_print.h) share: a marker drawn into
// the board's print at whole print pixels, with its corners as the print's keypoints.

#include <waymark/core/target_print.h>
#include <waymark/markers/family.h>

namespace waymark::internal {

// Draws marker `id` of `family`, `px_per_cell` print pixels a cell and no quiet zone, with its
// top-left pixel at (left_px, top_px) of print.gray, and appends its printed square's corners
// (TL, TR, BR, BL as printed) in the target frame to print.keypoints_in_target. `print` must have
// its metres_per_pixel and top_left_in_target_m set; the marker must lie inside its image.
void add_printed_marker(TargetPrint& print, const MarkerFamily& family, int id, int px_per_cell,
                        int left_px, int top_px);

}  // namespace waymark::internal
