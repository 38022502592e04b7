#pragma once
// The printable image of a grid board of markers (boards/marker_board.h: OpenCV 4.6's
// GridBoard layout, ids 0, 1, ... row by row from the top-left as printed), as the renderer
// textures a plane with it. The board frame is that of every planar target
// (docs/ARCHITECTURE.md): origin at the centre of the markers' extent, x right, y up as printed,
// z out of the printed face.

#include <waymark/boards/marker_board.h>
#include <waymark/core/target_print.h>

namespace waymark {

// Print pixels per marker cell that print_grid_board uses when the caller does not choose.
inline constexpr int kGridPrintPxPerCell = 6;

// The board with a white margin of `margin_cells` marker cells on every side (the markers' quiet
// zone; two, as waymark print's sheet has), in whole print pixels. Each marker cell is
// `px_per_cell` print pixels and the gap the whole number of print pixels nearest to gap_m, so
// the gap as printed may differ from the spec by up to half a print pixel; metres_per_pixel makes
// the marker exactly marker_m. The keypoints are where the markers are drawn: every marker's
// printed-square corners TL, TR, BR, BL as printed, marker after marker in id order
// (4 * marker_count() points). Throws InvalidArgument for a bad spec, px_per_cell < 1, a negative
// margin or an image of more than kMaxImagePixels (core/image_view.h; a gap huge beside the
// marker).
TargetPrint print_grid_board(const GridBoardSpec& board, int px_per_cell = kGridPrintPxPerCell,
                             double margin_cells = 2.0);

}  // namespace waymark
