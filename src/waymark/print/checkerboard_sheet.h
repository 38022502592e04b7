#pragma once
// A printable page (vector_page.h) of a checkerboard at exact size.
//
// Layout: the (COLS+1) x (ROWS+1) squares of side square_m with the top-left square black
// (Checkerboard::print's convention), a white margin of one square on every side (detectors need
// light paper around the outer squares), and below the margin a band of kLabelBandM holding the
// label, e.g. "checkerboard 9x6 inner corners (10x7 squares), square 25mm". The content is as wide
// as the margined board or the label, whichever is more, with the board centred in it; on fit
// paper the page is exactly the content, on a4 or letter the content is centred on the page
// (portrait if it fits, else landscape).

#include <waymark/boards/checkerboard.h>
#include <waymark/print/vector_page.h>

namespace waymark {

struct CheckerboardSheet {
  VectorPage page;
  // Outer top-left corner of the top-left square on the page (page coordinates, metres, y down).
  double board_left_m = 0;
  double board_top_m = 0;
};

// White margin around the squares, in squares.
constexpr double kCheckerboardSheetMarginSquares = 1.0;

// Throws InvalidArgument when the board does not fit `paper` either way round.
CheckerboardSheet checkerboard_sheet(const Checkerboard& board, const Paper& paper);

}  // namespace waymark
