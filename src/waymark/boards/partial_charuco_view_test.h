#pragma once
// Partly visible ChArUco boards for tests: a view of sim/charuco_views.h cut to a part of the
// image (the camera's principal point moved with it), with the true image position of every
// inner chessboard corner. The marker fraction is fixed at one whose print has whole pixels
// for both the marker and the square (0.5 or 0.75 at 6 px per cell), so the printed corners
// are exactly where the spec puts them.

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include <waymark/boards/marker_board.h>
#include <waymark/core/camera.h>
#include <waymark/core/rigid3.h>
#include <waymark/sim/charuco_views.h>

namespace waymark::testing {

struct PartialCharucoView {
  cv::Mat gray;  // the cut image
  Camera camera;
  CharucoBoardSpec board;
  Rigid3 camera_from_board;
  // By OpenCV's corner id; nullopt for a corner outside the cut image (2 px margin).
  std::vector<std::optional<Eigen::Vector2d>> corners_px;
};

// `keep` is the part of the full view's image that is kept.
inline PartialCharucoView partial_charuco_view(CharucoViewSpec spec, double marker_fraction,
                                               std::uint64_t seed, const cv::Rect& keep) {
  spec.min_marker_fraction = spec.max_marker_fraction = marker_fraction;
  const CharucoView view = random_charuco_view(spec, seed);
  const Camera full =
      Camera::from_horizontal_fov_deg(spec.horizontal_fov_deg, spec.width_px, spec.height_px);
  PartialCharucoView part;
  part.gray = view.rendered.gray(keep).clone();
  part.camera = Camera(full.fx_px(), full.fy_px(), full.cx_px() - keep.x, full.cy_px() - keep.y,
                       keep.width, keep.height);
  part.board = spec.board;
  part.board.marker_m = spec.board.square_m * marker_fraction;
  part.camera_from_board = view.rendered.truth[0].camera_from_target;
  for (const Eigen::Vector3d& corner : charuco_corners_in_board(part.board)) {
    const Eigen::Vector2d px = *part.camera.project(part.camera_from_board * corner);
    const bool inside =
        px.x() >= 2 && px.y() >= 2 && px.x() <= keep.width - 3 && px.y() <= keep.height - 3;
    part.corners_px.push_back(inside ? std::optional(px) : std::nullopt);
  }
  return part;
}

}  // namespace waymark::testing
