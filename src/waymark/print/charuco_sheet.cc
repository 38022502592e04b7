#include <waymark/print/charuco_sheet.h>

#include <algorithm>
#include <string>

#include <Eigen/Core>

#include <waymark/boards/marker_board.h>
#include <waymark/core/units.h>
#include <waymark/markers/family.h>

namespace waymark {

CharucoSheet charuco_sheet(const CharucoBoardSpec& board, const Paper& paper) {
  board.validate();
  const MarkerFamily& family = marker_family(board.family);
  const double margin_m = kCharucoSheetMarginSquares * board.square_m;
  const double framed_width_m = board.squares_x * board.square_m + 2 * margin_m;
  const double framed_height_m = board.squares_y * board.square_m + 2 * margin_m;
  const std::string label = "charuco " + std::to_string(board.squares_x) + "x" +
                            std::to_string(board.squares_y) + " squares of " +
                            format_length(board.square_m) + ", " + board.family + " markers of " +
                            format_length(board.marker_m);
  const double label_width_m = estimated_text_width_m(label, kLabelFontSizeM);
  const double content_width_m = std::max(framed_width_m, label_width_m);
  const PagePlacement placed =
      place_on_paper(paper, content_width_m, framed_height_m + kLabelBandM, "charuco board");

  CharucoSheet sheet;
  sheet.page.width_m = placed.page_width_m;
  sheet.page.height_m = placed.page_height_m;
  const double framed_left_m = placed.content_left_m + 0.5 * (content_width_m - framed_width_m);
  sheet.board_left_m = framed_left_m + margin_m;
  sheet.board_top_m = placed.content_top_m + margin_m;
  add_black_cell_runs(sheet.page, sheet.board_left_m, sheet.board_top_m, board.square_m,
                      board.squares_x, board.squares_y,
                      [](int col, int row) { return (col + row) % 2 == 0; });
  const int cells = family.grid_cells();
  const double cell_m = board.marker_m / cells;
  const double inset_m = 0.5 * (board.square_m - board.marker_m);
  for (int id = 0; id < board.marker_count(); ++id) {
    const Eigen::Vector2i square = charuco_marker_square(board, id);
    const std::uint64_t code = family.code(id);
    add_black_cell_runs(sheet.page, sheet.board_left_m + square.x() * board.square_m + inset_m,
                        sheet.board_top_m + square.y() * board.square_m + inset_m, cell_m, cells,
                        cells, [&](int col, int row) {
                          return !family.is_white(code, {col, row});
                        });
  }
  sheet.page.labels.push_back(
      PageText{label, placed.content_left_m + 0.5 * (content_width_m - label_width_m),
               placed.content_top_m + framed_height_m + kLabelBaselineM, kLabelFontSizeM});
  return sheet;
}

}  // namespace waymark
