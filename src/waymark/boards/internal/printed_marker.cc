#include <waymark/boards/internal/printed_marker.h>

#include <array>

#include <Eigen/Core>

#include <waymark/markers/marker_geometry.h>
#include <waymark/markers/marker_print.h>

namespace waymark::internal {

void add_printed_marker(TargetPrint& print, const MarkerFamily& family, int id, int px_per_cell,
                        int left_px, int top_px) {
  const int marker_px = family.grid_cells() * px_per_cell;
  const double s = print.metres_per_pixel;
  const double side_m = marker_px * s;
  const TargetPrint marker = print_marker(family, id, side_m, px_per_cell, 0);
  marker.gray.copyTo(print.gray(cv::Rect(left_px, top_px, marker_px, marker_px)));
  // The marker's centre in the target frame (print rows grow downward, y upward).
  const Eigen::Vector3d centre((left_px + 0.5 * marker_px) * s + print.top_left_in_target_m.x(),
                               print.top_left_in_target_m.y() - (top_px + 0.5 * marker_px) * s, 0);
  for (const Eigen::Vector3d& corner : marker_corners_in_marker(side_m)) {
    print.keypoints_in_target.push_back(centre + corner);
  }
}

}  // namespace waymark::internal
