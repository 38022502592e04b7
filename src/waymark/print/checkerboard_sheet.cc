#include <waymark/print/checkerboard_sheet.h>

#include <algorithm>
#include <string>

#include <waymark/core/error.h>
#include <waymark/core/units.h>

namespace waymark {
namespace {

// What a board of this square takes on paper: the squares, their margin and the label below.
struct SheetContent {
  double framed_width_m = 0;
  double framed_height_m = 0;
  std::string label;
  double label_width_m = 0;

  double width_m() const { return std::max(framed_width_m, label_width_m); }
  double height_m() const { return framed_height_m + kLabelBandM; }
};

SheetContent sheet_content(const CheckerboardGrid& grid, double square_m) {
  const double margin_m = kCheckerboardSheetMarginSquares * square_m;
  SheetContent content;
  content.framed_width_m = (grid.cols + 1) * square_m + 2 * margin_m;
  content.framed_height_m = (grid.rows + 1) * square_m + 2 * margin_m;
  content.label = "checkerboard " + grid.describe() + ", square " + format_length(square_m);
  content.label_width_m = estimated_text_width_m(content.label, kLabelFontSizeM);
  return content;
}

bool fits(const Paper& paper, const SheetContent& content) {
  for (const Orientation orientation : {Orientation::kPortrait, Orientation::kLandscape}) {
    if (try_place_on_paper(paper, orientation, content.width_m(), content.height_m())) return true;
  }
  return false;
}

// The largest square, in whole tenths of a millimetre, whose board fits the paper; 0 when none
// does. The content grows with the square, so the first size that fits going down from the
// bound of the squares alone is the largest.
double largest_fitting_square_m(const CheckerboardGrid& grid, const Paper& paper) {
  const double long_side_m = std::max(paper.width_m, paper.height_m) - 2 * kPaperMarginM;
  const double squares_with_margins =
      std::min(grid.cols, grid.rows) + 1 + 2 * kCheckerboardSheetMarginSquares;
  for (int tenths_mm = static_cast<int>(long_side_m / squares_with_margins * 1e4); tenths_mm > 0;
       --tenths_mm) {
    if (fits(paper, sheet_content(grid, tenths_mm * 1e-4))) return tenths_mm * 1e-4;
  }
  return 0;
}

}  // namespace

CheckerboardSheet checkerboard_sheet(const Checkerboard& board, const Paper& paper) {
  const int squares_x = board.grid().cols + 1;
  const int squares_y = board.grid().rows + 1;
  const double square_m = board.square_m();
  const double margin_m = kCheckerboardSheetMarginSquares * square_m;
  const SheetContent content = sheet_content(board.grid(), square_m);
  const double framed_width_m = content.framed_width_m;
  const double framed_height_m = content.framed_height_m;
  const std::string& label = content.label;
  const double label_width_m = content.label_width_m;
  const double content_width_m = content.width_m();
  if (!fits(paper, content)) {
    const double largest_m = largest_fitting_square_m(board.grid(), paper);
    const std::string size =
        std::to_string(board.grid().cols) + "x" + std::to_string(board.grid().rows);
    throw InvalidArgument(
        "checkerboard " + board.grid().describe() + " of " + format_length(square_m) +
        " squares with its margin and label needs " + format_length(content.width_m()) + " x " +
        format_length(content.height_m()) + ", more than " + paper.name +
        " paper holds inside its " + format_length(kPaperMarginM) + " margins" +
        (largest_m > 0 ? "; the largest square of this grid that fits is " +
                             format_length(largest_m) + " (checkerboard:" + size + ":" +
                             format_length(largest_m) + "), or use --page fit"
                       : "; use --page fit"));
  }
  const PagePlacement placement = place_on_paper(paper, content_width_m, content.height_m(), label);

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
