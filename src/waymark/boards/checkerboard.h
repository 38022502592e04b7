#pragma once
// A checkerboard target: its inner-corner grid, its square side, and its geometry in the board
// frame. Conventions (docs/ARCHITECTURE.md): the grid is COLSxROWS inner corners (OpenCV's), so the
// board has (COLS+1)x(ROWS+1) squares; printed with a black top-left square; the board frame has
// its origin at the true centre (the intersection of the diagonals), x right, y up as printed, z
// out of the printed face. Corners are numbered row by row from the top-left inner corner: index =
// row * cols + col.

#include <string>
#include <vector>

#include <Eigen/Core>

#include <waymark/core/target_print.h>

namespace waymark {

struct CheckerboardGrid {
  int cols = 0;  // inner corners per row (squares per row - 1)
  int rows = 0;  // inner corners per column (squares per column - 1)

  int corner_count() const { return cols * rows; }
  // A board whose square counts are one odd and one even looks different after a half turn,
  // so its corner order is unique; any other board is symmetric under some rotation and its
  // orientation cannot be told from the image alone.
  bool orientation_unique() const;
  // "9x6 inner corners (10x7 squares)": messages state both counts, since users mix them up.
  std::string describe() const;
  // More corners than any camera resolves in one view (a 1920 px image would show squares of
  // 7 px); the bound keeps a typo like 100000x100000 from printing a sheet of gigabytes.
  static constexpr int kMaxCornersPerSide = 256;
  // Throws InvalidArgument unless both counts are 2..kMaxCornersPerSide.
  void validate() const;
};

class Checkerboard {
 public:
  Checkerboard(CheckerboardGrid grid, double square_m);

  const CheckerboardGrid& grid() const { return grid_; }
  double square_m() const { return square_m_; }

  // Inner corners in the board frame (z = 0), in the documented order.
  std::vector<Eigen::Vector3d> corners_in_board() const;
  Eigen::Vector3d corner_in_board(int col, int row) const;

  // The printable image: squares of `px_per_square` pixels and a white quiet zone of
  // `margin_squares` squares on every side (detectors need a light border around the board).
  TargetPrint print(int px_per_square, double margin_squares = 1.0) const;

 private:
  CheckerboardGrid grid_;
  double square_m_;
};

}  // namespace waymark
