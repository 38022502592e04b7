#include <waymark/boards/charuco_print.h>

#include <cmath>

#include <waymark/boards/internal/printed_marker.h>
#include <waymark/core/error.h>
#include <waymark/core/image_view.h>
#include <waymark/markers/family.h>

namespace waymark {
namespace {

void require(bool ok, const std::string& message) {
  if (!ok) throw InvalidArgument("charuco board: " + message);
}

}  // namespace

void CharucoBoardSpec::validate() const {
  require(squares_x >= 2 && squares_y >= 2, "it needs at least 2x2 squares, got " +
                                                std::to_string(squares_x) + "x" +
                                                std::to_string(squares_y));
  require(squares_x <= kMaxSquaresPerSide && squares_y <= kMaxSquaresPerSide,
          std::to_string(squares_x) + "x" + std::to_string(squares_y) +
              " squares is too large: at most " + std::to_string(kMaxSquaresPerSide) +
              " squares a side");
  require(std::isfinite(square_m) && square_m > 0, "square_m must be positive");
  require(std::isfinite(marker_m) && marker_m > 0 && marker_m < square_m,
          "marker_m must be positive and smaller than square_m");
  const MarkerFamily& markers = marker_family(family);  // throws for an unknown name
  require(markers.code_count() >= marker_count(),
          family + " has " + std::to_string(markers.code_count()) + " ids, too few for the " +
              std::to_string(marker_count()) + " markers of a " + std::to_string(squares_x) + "x" +
              std::to_string(squares_y) + " board");
}

TargetPrint print_charuco_board(const CharucoBoardSpec& board, int px_per_cell,
                                double margin_squares) {
  board.validate();
  require(px_per_cell >= 1, "px_per_cell must be at least 1");
  require(std::isfinite(margin_squares) && margin_squares >= 0,
          "margin_squares must be zero or positive");
  const MarkerFamily& family = marker_family(board.family);
  const int marker_px = family.grid_cells() * px_per_cell;
  // Checked in floating point before anything is rounded to int: a marker tiny beside its square
  // would overflow it.
  const double square_px_estimate = marker_px * board.square_m / board.marker_m;
  const double pixels_estimate = (board.squares_x + 2 * margin_squares) * square_px_estimate *
                                 (board.squares_y + 2 * margin_squares) * square_px_estimate;
  require(pixels_estimate <= kMaxImagePixels,
          "its print of about " + std::to_string(pixels_estimate * 1e-6) +
              " megapixels is above the limit of " + std::to_string(kMaxImagePixels * 1e-6) +
              "; make the marker larger beside the square or px_per_cell smaller");
  // The square as near as whole pixels allow with (square - marker) even: the marker centred.
  int square_px = static_cast<int>(std::lround(square_px_estimate));
  if ((square_px - marker_px) % 2 != 0) ++square_px;
  const int inset_px = (square_px - marker_px) / 2;
  const int margin_px = static_cast<int>(std::lround(margin_squares * square_px));
  const int width_px = board.squares_x * square_px + 2 * margin_px;
  const int height_px = board.squares_y * square_px + 2 * margin_px;

  TargetPrint print;
  print.gray = cv::Mat(height_px, width_px, CV_8UC1, cv::Scalar(255));
  print.metres_per_pixel = board.marker_m / marker_px;
  const double s = print.metres_per_pixel;
  print.top_left_in_target_m = Eigen::Vector2d(-0.5 * width_px * s, 0.5 * height_px * s);
  int id = 0;
  for (int row = 0; row < board.squares_y; ++row) {
    for (int col = 0; col < board.squares_x; ++col) {
      const cv::Rect square(margin_px + col * square_px, margin_px + row * square_px, square_px,
                            square_px);
      if ((row + col) % 2 == 0) {  // the top-left square is black
        print.gray(square).setTo(0);
        continue;
      }
      internal::add_printed_marker(print, family, id++, px_per_cell, square.x + inset_px,
                                   square.y + inset_px);
    }
  }
  return print;
}

}  // namespace waymark
