#include <waymark/markers/marker_print.h>

#include <cmath>
#include <cstring>
#include <vector>

#include <waymark/core/error.h>
#include <waymark/markers/marker_geometry.h>

namespace waymark {

TargetPrint print_marker(const MarkerFamily& family, int id, double side_m, int px_per_cell,
                         double quiet_zone_cells) {
  const std::uint64_t code = family.code(id);
  const std::array<Eigen::Vector3d, 4> corners = marker_corners_in_marker(side_m);
  if (px_per_cell < 1) throw InvalidArgument("px_per_cell must be at least 1");
  if (!(quiet_zone_cells >= 0) || !std::isfinite(quiet_zone_cells)) {
    throw InvalidArgument("quiet_zone_cells must be zero or positive");
  }
  const int quiet_px = static_cast<int>(std::lround(quiet_zone_cells * px_per_cell));
  const int cells = family.grid_cells();
  const int square_px = cells * px_per_cell;
  TargetPrint print;
  print.gray =
      cv::Mat(square_px + 2 * quiet_px, square_px + 2 * quiet_px, CV_8UC1, cv::Scalar(255));
  // One pixel row per row of cells, copied px_per_cell times: printing many markers (tests,
  // sheets of a board) stays cheap at any resolution.
  std::vector<std::uint8_t> row(static_cast<std::size_t>(square_px));
  for (int y = 0; y < cells; ++y) {
    for (int x = 0; x < cells; ++x) {
      const std::uint8_t value = family.is_white(code, MarkerCell{x, y}) ? 255 : 0;
      std::memset(row.data() + x * px_per_cell, value, static_cast<std::size_t>(px_per_cell));
    }
    for (int i = 0; i < px_per_cell; ++i) {
      std::memcpy(print.gray.ptr<std::uint8_t>(quiet_px + y * px_per_cell + i) + quiet_px,
                  row.data(), row.size());
    }
  }
  print.metres_per_pixel = side_m / square_px;
  const double quiet_m = quiet_px * print.metres_per_pixel;
  print.top_left_in_target_m = Eigen::Vector2d(corners[0].x() - quiet_m, corners[0].y() + quiet_m);
  print.keypoints_in_target.assign(corners.begin(), corners.end());
  return print;
}

}  // namespace waymark
