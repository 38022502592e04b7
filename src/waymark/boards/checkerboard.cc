#include <waymark/boards/checkerboard.h>

#include <cmath>

#include <waymark/core/error.h>

namespace waymark {

bool CheckerboardGrid::orientation_unique() const { return (cols + rows) % 2 == 1; }

std::string CheckerboardGrid::describe() const {
  return std::to_string(cols) + "x" + std::to_string(rows) + " inner corners (" +
         std::to_string(cols + 1) + "x" + std::to_string(rows + 1) + " squares)";
}

void CheckerboardGrid::validate() const {
  if (cols < 2 || rows < 2) {
    throw InvalidArgument("checkerboard grid " + std::to_string(cols) + "x" + std::to_string(rows) +
                          " is too small: it needs at least 2x2 inner corners (3x3 squares); "
                          "the grid counts inner corners, not squares");
  }
  if (cols > kMaxCornersPerSide || rows > kMaxCornersPerSide) {
    throw InvalidArgument("checkerboard grid " + std::to_string(cols) + "x" + std::to_string(rows) +
                          " is too large: at most " + std::to_string(kMaxCornersPerSide) +
                          " inner corners a side");
  }
}

Checkerboard::Checkerboard(CheckerboardGrid grid, double square_m)
    : grid_(grid), square_m_(square_m) {
  grid_.validate();
  if (!(square_m_ > 0) || !std::isfinite(square_m_)) {
    throw InvalidArgument("checkerboard square side must be positive");
  }
}

Eigen::Vector3d Checkerboard::corner_in_board(int col, int row) const {
  return {(col - 0.5 * (grid_.cols - 1)) * square_m_, (0.5 * (grid_.rows - 1) - row) * square_m_,
          0.0};
}

std::vector<Eigen::Vector3d> Checkerboard::corners_in_board() const {
  std::vector<Eigen::Vector3d> corners;
  corners.reserve(grid_.corner_count());
  for (int row = 0; row < grid_.rows; ++row) {
    for (int col = 0; col < grid_.cols; ++col) corners.push_back(corner_in_board(col, row));
  }
  return corners;
}

TargetPrint Checkerboard::print(int px_per_square, double margin_squares) const {
  if (px_per_square < 1) throw InvalidArgument("px_per_square must be at least 1");
  if (margin_squares < 0) throw InvalidArgument("margin_squares must not be negative");
  const int margin_px = static_cast<int>(std::lround(margin_squares * px_per_square));
  const int squares_x = grid_.cols + 1;
  const int squares_y = grid_.rows + 1;
  TargetPrint print;
  print.gray = cv::Mat(squares_y * px_per_square + 2 * margin_px,
                       squares_x * px_per_square + 2 * margin_px, CV_8UC1, cv::Scalar(255));
  for (int sy = 0; sy < squares_y; ++sy) {
    for (int sx = 0; sx < squares_x; ++sx) {
      if ((sx + sy) % 2 != 0) continue;  // the top-left square (0,0) is black
      print
          .gray(cv::Rect(margin_px + sx * px_per_square, margin_px + sy * px_per_square,
                         px_per_square, px_per_square))
          .setTo(0);
    }
  }
  print.metres_per_pixel = square_m_ / px_per_square;
  // The squares' outer edge lies one square beyond the extreme inner corners.
  const Eigen::Vector3d top_left_corner = corner_in_board(0, 0);
  print.top_left_in_target_m =
      Eigen::Vector2d(top_left_corner.x() - square_m_ - margin_px * print.metres_per_pixel,
                      top_left_corner.y() + square_m_ + margin_px * print.metres_per_pixel);
  print.keypoints_in_target = corners_in_board();
  return print;
}

}  // namespace waymark
