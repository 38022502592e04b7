#pragma once
// A printable page (vector_page.h) of a grid board of markers at exact size.
//
// Layout: the markers_x x markers_y markers of side marker_m in OpenCV 4.6's layout
// (boards/marker_board.h: ids 0, 1, ... row by row from the top-left as printed, gap_m of white
// between neighbours), a white margin of kGridSheetMarginCells marker cells on every side, and
// below it a band of kLabelBandM holding the label, e.g. "grid 3x2 markers of 50mm, gaps of 67.5mm,
// apriltag_36h11". The content is centred on a4 or letter paper (portrait if it fits, else
// landscape); on fit paper the page is the content. Every marker edge lies exactly where the spec
// puts it (no print pixels).

#include <waymark/boards/marker_board.h>
#include <waymark/print/vector_page.h>

namespace waymark {

// The white paper around the markers, in cells of the marker: twice the markers' default quiet
// zone (markers/marker_print.h), enough for any detector whatever the gap, and small beside
// the board, where a margin of one gap would not be when gaps are wide.
constexpr double kGridSheetMarginCells = 2;

struct GridSheet {
  VectorPage page;
  // Top-left corner of the top-left marker on the page (page coordinates, metres, y down).
  double board_left_m = 0;
  double board_top_m = 0;
};

// Throws InvalidArgument for a bad spec, or when the board does not fit `paper` either way round.
GridSheet grid_sheet(const GridBoardSpec& board, const Paper& paper);

}  // namespace waymark
