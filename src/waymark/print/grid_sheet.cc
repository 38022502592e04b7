#include <waymark/print/grid_sheet.h>

#include <string>
#include <utility>

#include <waymark/core/units.h>
#include <waymark/markers/family.h>
#include <waymark/print/board_page.h>

namespace waymark {

GridSheet grid_sheet(const GridBoardSpec& board, const Paper& paper) {
  board.validate();
  const MarkerFamily& family = marker_family(board.family);
  const std::string label = "grid " + std::to_string(board.markers_x) + "x" +
                            std::to_string(board.markers_y) + " markers of " +
                            format_length(board.marker_m) + ", gaps of " +
                            format_length(board.gap_m) + ", " + board.family;
  const double pitch_m = board.marker_m + board.gap_m;
  FramedBoardPage framed = framed_board_page(
      board.markers_x * pitch_m - board.gap_m, board.markers_y * pitch_m - board.gap_m,
      kGridSheetMarginCells * board.marker_m / family.grid_cells(), label, paper, "grid board");

  GridSheet sheet{std::move(framed.page), framed.board_left_m, framed.board_top_m};
  for (int id = 0; id < board.marker_count(); ++id) {
    add_marker_cells(sheet.page, family, id, sheet.board_left_m + (id % board.markers_x) * pitch_m,
                     sheet.board_top_m + (id / board.markers_x) * pitch_m, board.marker_m);
  }
  return sheet;
}

}  // namespace waymark
