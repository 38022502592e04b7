#include <waymark/boards/grid_print.h>

#include <cmath>
#include <string>

#include <waymark/boards/internal/printed_marker.h>
#include <waymark/core/error.h>
#include <waymark/core/image_view.h>
#include <waymark/markers/family.h>

namespace waymark {
namespace {

void require(bool ok, const std::string& message) {
  if (!ok) throw InvalidArgument("grid board print: " + message);
}

}  // namespace

TargetPrint print_grid_board(const GridBoardSpec& board, int px_per_cell, double margin_cells) {
  board.validate();
  require(px_per_cell >= 1, "px_per_cell must be at least 1");
  require(std::isfinite(margin_cells) && margin_cells >= 0,
          "margin_cells must be zero or positive");
  const MarkerFamily& family = marker_family(board.family);
  const int marker_px = family.grid_cells() * px_per_cell;
  const double px_per_m = marker_px / board.marker_m;
  // Checked in floating point before anything is rounded to int: a gap huge beside the marker
  // would overflow it.
  const double gap_px_estimate = board.gap_m * px_per_m;
  const double margin_px_estimate = margin_cells * px_per_cell;
  const double pixels_estimate =
      (board.markers_x * (marker_px + gap_px_estimate) + 2 * margin_px_estimate) *
      (board.markers_y * (marker_px + gap_px_estimate) + 2 * margin_px_estimate);
  require(pixels_estimate <= kMaxImagePixels,
          "its print of about " + std::to_string(pixels_estimate * 1e-6) +
              " megapixels is above the limit of " + std::to_string(kMaxImagePixels * 1e-6) +
              "; make the gap smaller beside the marker or px_per_cell smaller");
  const int gap_px = static_cast<int>(std::lround(gap_px_estimate));
  const int margin_px = static_cast<int>(std::lround(margin_px_estimate));
  const int pitch_px = marker_px + gap_px;
  const int width_px = board.markers_x * pitch_px - gap_px + 2 * margin_px;
  const int height_px = board.markers_y * pitch_px - gap_px + 2 * margin_px;

  TargetPrint print;
  print.gray = cv::Mat(height_px, width_px, CV_8UC1, cv::Scalar(255));
  print.metres_per_pixel = board.marker_m / marker_px;
  const double s = print.metres_per_pixel;
  print.top_left_in_target_m = Eigen::Vector2d(-0.5 * width_px * s, 0.5 * height_px * s);
  for (int id = 0; id < board.marker_count(); ++id) {
    internal::add_printed_marker(print, family, id, px_per_cell,
                                 margin_px + (id % board.markers_x) * pitch_px,
                                 margin_px + (id / board.markers_x) * pitch_px);
  }
  return print;
}

}  // namespace waymark
