#pragma once
// A printable page (vector_page.h) of a ChArUco board at exact size.
//
// Layout: the squares_x x squares_y squares of side square_m in OpenCV 4.6's layout
// (boards/charuco_print.h: the top-left square black, marker 0 in the first white square, ids
// row by row), each marker of side marker_m centred in its white square, a white margin of
// kCharucoSheetMarginSquares squares on every side, and below it a band of kLabelBandM holding the
// label, e.g. "charuco 5x7 squares of 40mm, aruco_6x6_250 markers of 20mm". The content is centred
// on a4 or letter paper (portrait if it fits, else landscape); on fit paper the page is the
// content. Every square and marker edge lies exactly where the spec puts it (no print pixels).

#include <waymark/boards/charuco_print.h>
#include <waymark/print/vector_page.h>

namespace waymark {

// White margin around the squares, in squares.
constexpr double kCharucoSheetMarginSquares = 0.5;

struct CharucoSheet {
  VectorPage page;
  // Outer top-left corner of the top-left square on the page (page coordinates, metres, y down).
  double board_left_m = 0;
  double board_top_m = 0;
};

// Throws InvalidArgument for a bad spec, or when the board does not fit `paper` either way round.
CharucoSheet charuco_sheet(const CharucoBoardSpec& board, const Paper& paper);

}  // namespace waymark
