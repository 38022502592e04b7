#pragma once
// What the printed sheets of boards share (charuco_sheet.h, grid_sheet.h, marker_sheet.h): a
// marker's cells inked at a place on the page, and a board framed by white paper with its label
// below, centred on the paper.

#include <string>
#include <string_view>

#include <waymark/markers/family.h>
#include <waymark/print/vector_page.h>

namespace waymark {

// Inks marker `id` of `family` as its printed square of side `side_m` (family.h's marker size)
// with its top-left corner at (left_m, top_m) on the page: one cell of side_m / grid_cells() per
// cell that MarkerFamily::is_white() says is not white.
void add_marker_cells(VectorPage& page, const MarkerFamily& family, int id, double left_m,
                      double top_m, double side_m);

// A page holding a board of board_width_m x board_height_m, with margin_m of white paper on every
// side and below that a band of kLabelBandM holding `label`, centred on `paper` (portrait if it
// fits, else landscape; on fit paper the page is the content).
struct FramedBoardPage {
  VectorPage page;  // the label is in page.labels; the board's ink is for the caller to add
  // Top-left corner of the board's extent (inside the margin) on the page, metres, y down.
  double board_left_m = 0;
  double board_top_m = 0;
};

// Throws InvalidArgument naming `what` when the content fits `paper` neither way round.
FramedBoardPage framed_board_page(double board_width_m, double board_height_m, double margin_m,
                                  const std::string& label, const Paper& paper,
                                  std::string_view what);

}  // namespace waymark
