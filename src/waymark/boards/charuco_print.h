#pragma once
// The printable image of a ChArUco board (a checkerboard with a marker in each white square) in
// OpenCV 4.6's layout, so a board printed by OpenCV and one printed here are the same board:
//   * squares_x x squares_y squares, the top-left one black (OpenCV 4.6 draws every board so;
//     before 4.6, boards with an even number of rows started with a white square);
//   * a marker centred in every white square, ids 0, 1, 2, ... row by row from the top-left
//     white square as printed (cv::aruco::CharucoBoard::create's ids 0..N-1), each marker
//     upright (its top-left corner toward the board's top-left).
// This is the print only; detecting and solving a ChArUco board as one target is to come.
// The board frame is that of every planar target (docs/ARCHITECTURE.md): origin at the centre of
// the squares, x right, y up as printed, z out of the printed face.

#include <string>

#include <waymark/core/target_print.h>

namespace waymark {

struct CharucoBoardSpec {
  // Most squares a side: as many as a checkerboard's corners (Checkerboard::kMaxCornersPerSide).
  static constexpr int kMaxSquaresPerSide = 256;
  int squares_x = 5;  // squares per row, 2..kMaxSquaresPerSide
  int squares_y = 7;  // squares per column, 2..kMaxSquaresPerSide
  double square_m = 0.04;
  // Side of each marker's printed square (family.h), < square_m. OpenCV's tutorial board has
  // 0.02 in 0.04 squares; 0.7..0.8 of the square is common for calibration boards.
  double marker_m = 0.02;
  std::string family = "aruco_6x6_250";  // family.h name; it needs marker_count() ids

  // White squares: one marker each.
  int marker_count() const { return squares_x * squares_y / 2; }
  // Throws InvalidArgument naming the first bad field.
  void validate() const;
};

// Print pixels per marker cell that print_charuco_board uses when the caller does not choose.
inline constexpr int kCharucoPrintPxPerCell = 6;

// The board with a white margin of `margin_squares` squares on every side (rounded to whole
// print pixels). Each marker cell is `px_per_cell` print pixels; the square is the whole number
// of print pixels nearest to square_m / marker_m marker sides that leaves the marker centred on
// whole pixels, so a square or marker as printed may differ from the spec by up to one print
// pixel (0.3 % of the marker at the default resolution); metres_per_pixel makes the marker
// exactly marker_m. The keypoints are where the markers are drawn: every marker's printed-square
// corners TL, TR, BR, BL as printed, marker after marker in id order (4 * marker_count()
// points). Throws InvalidArgument for a bad spec, px_per_cell < 1, a negative margin or an image
// of more than kMaxImagePixels (core/image_view.h; a marker tiny beside its square).
TargetPrint print_charuco_board(const CharucoBoardSpec& board,
                                int px_per_cell = kCharucoPrintPxPerCell,
                                double margin_squares = 0.5);

}  // namespace waymark
