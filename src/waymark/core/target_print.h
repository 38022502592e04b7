#pragma once
// The printable image of a planar target and where it lies in the target's frame: what the
// renderer textures a plane with and what `waymark print` writes. Every target (checkerboard,
// marker, board, map sheet) produces one, so the renderer needs to know no target type.

#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

namespace waymark {

struct TargetPrint {
  // CV_8UC1, 0 = black ink, 255 = white paper; row 0 is the top of the target as printed.
  cv::Mat gray;
  // Where the outer top-left corner of pixel (0,0) lies in the target frame (x right, y up,
  // z toward the viewer, metres). Pixel (c, r) covers x in [x0 + c*s, x0 + (c+1)*s] and
  // y in [y0 - (r+1)*s, y0 - r*s] with s = metres_per_pixel.
  Eigen::Vector2d top_left_in_target_m = Eigen::Vector2d::Zero();
  double metres_per_pixel = 0;
  // The target's ground-truth points (checkerboard inner corners, marker corners) in its own
  // frame, in the target's documented order; z = 0.
  std::vector<Eigen::Vector3d> keypoints_in_target;

  double width_m() const { return gray.cols * metres_per_pixel; }
  double height_m() const { return gray.rows * metres_per_pixel; }
};

}  // namespace waymark
