#include <waymark/markers/marker_geometry.h>

#include <cmath>
#include <string>

#include <waymark/core/error.h>

namespace waymark {
namespace {

std::array<Eigen::Vector3d, 4> square_corners(double left_m, double top_m, double side_m) {
  return {Eigen::Vector3d(left_m, top_m, 0), Eigen::Vector3d(left_m + side_m, top_m, 0),
          Eigen::Vector3d(left_m + side_m, top_m - side_m, 0),
          Eigen::Vector3d(left_m, top_m - side_m, 0)};
}

// `square` names the side for the message: "the printed square's" or "the border square's".
void check_side(double side_m, const char* square = "the printed square's") {
  if (!(side_m > 0) || !std::isfinite(side_m)) {
    throw InvalidArgument("marker side " + std::to_string(side_m) + " m must be positive (" +
                          square + " side in metres)");
  }
}

}  // namespace

std::array<Eigen::Vector3d, 4> marker_corners_in_marker(double side_m) {
  check_side(side_m);
  return square_corners(-0.5 * side_m, 0.5 * side_m, side_m);
}

std::array<Eigen::Vector3d, 4> border_corners_in_marker(const MarkerFamily& family, double side_m) {
  check_side(side_m);
  const double offset_m = side_m * family.border_offset_cells() / family.grid_cells();
  return square_corners(-0.5 * side_m + offset_m, 0.5 * side_m - offset_m,
                        border_side_m(family, side_m));
}

double border_side_m(const MarkerFamily& family, double printed_side_m) {
  check_side(printed_side_m);
  return printed_side_m * family.border_side_cells() / family.grid_cells();
}

double printed_side_m(const MarkerFamily& family, double border_side_m) {
  check_side(border_side_m, "the border square's");
  return border_side_m * family.grid_cells() / family.border_side_cells();
}

}  // namespace waymark
