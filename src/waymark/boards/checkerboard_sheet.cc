#include <waymark/boards/checkerboard_sheet.h>

#include <algorithm>
#include <string>

#include <waymark/core/units.h>

namespace waymark {

CheckerboardSheet checkerboard_sheet(const Checkerboard& board, const Paper& paper) {
  const int squares_x = board.grid().cols + 1;
  const int squares_y = board.grid().rows + 1;
  const double square_m = board.square_m();
  const double margin_m = kCheckerboardSheetMarginSquares * square_m;
  const double framed_width_m = squares_x * square_m + 2 * margin_m;
  const double framed_height_m = squares_y * square_m + 2 * margin_m;
  const std::string label =
      "checkerboard " + board.grid().describe() + ", square " + format_length(square_m);
  const double label_width_m = estimated_text_width_m(label, kLabelFontSizeM);
  const double content_width_m = std::max(framed_width_m, label_width_m);
  const PagePlacement placement =
      place_on_paper(paper, content_width_m, framed_height_m + kLabelBandM,
                     "checkerboard " + board.grid().describe() + " of " + format_length(square_m) +
                         " squares with its margin and label");

  CheckerboardSheet sheet;
  sheet.page.width_m = placement.page_width_m;
  sheet.page.height_m = placement.page_height_m;
  const double framed_left_m = placement.content_left_m + 0.5 * (content_width_m - framed_width_m);
  sheet.board_left_m = framed_left_m + margin_m;
  sheet.board_top_m = placement.content_top_m + margin_m;
  add_black_cell_runs(sheet.page, sheet.board_left_m, sheet.board_top_m, square_m, squares_x,
                      squares_y, [](int col, int row) { return (col + row) % 2 == 0; });
  // The label starts under the board's left edge when it fits from there.
  const double content_right_m = placement.content_left_m + content_width_m;
  const double label_left_m = sheet.board_left_m + label_width_m <= content_right_m
                                  ? sheet.board_left_m
                                  : placement.content_left_m;
  sheet.page.labels.push_back(PageText{label, label_left_m,
                                       placement.content_top_m + framed_height_m + kLabelBaselineM,
                                       kLabelFontSizeM});
  return sheet;
}

}  // namespace waymark
