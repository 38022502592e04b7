#include <waymark/print/charuco_sheet.h>

#include <string>
#include <utility>

#include <Eigen/Core>

#include <waymark/boards/marker_board.h>
#include <waymark/core/units.h>
#include <waymark/markers/family.h>
#include <waymark/print/board_page.h>

namespace waymark {

CharucoSheet charuco_sheet(const CharucoBoardSpec& board, const Paper& paper) {
  board.validate();
  const MarkerFamily& family = marker_family(board.family);
  const std::string label = "charuco " + std::to_string(board.squares_x) + "x" +
                            std::to_string(board.squares_y) + " squares of " +
                            format_length(board.square_m) + ", " + board.family + " markers of " +
                            format_length(board.marker_m);
  FramedBoardPage framed =
      framed_board_page(board.squares_x * board.square_m, board.squares_y * board.square_m,
                        kCharucoSheetMarginSquares * board.square_m, label, paper, "charuco board");

  CharucoSheet sheet{std::move(framed.page), framed.board_left_m, framed.board_top_m};
  add_black_cell_runs(sheet.page, sheet.board_left_m, sheet.board_top_m, board.square_m,
                      board.squares_x, board.squares_y,
                      [](int col, int row) { return (col + row) % 2 == 0; });
  const double inset_m = 0.5 * (board.square_m - board.marker_m);
  for (int id = 0; id < board.marker_count(); ++id) {
    const Eigen::Vector2i square = charuco_marker_square(board, id);
    add_marker_cells(sheet.page, family, id,
                     sheet.board_left_m + square.x() * board.square_m + inset_m,
                     sheet.board_top_m + square.y() * board.square_m + inset_m, board.marker_m);
  }
  return sheet;
}

}  // namespace waymark
