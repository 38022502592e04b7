#pragma once
// Undistorted normalised coordinates (x/z, y/z) of the renderer's sample positions. Inverting a
// lens model exactly costs ~1 us per point, far too much for tens of millions of samples, so
// this inverts it exactly on a coarse grid of block corners (Camera::undistort_to_normalized),
// refines every pixel corner from there by a few fixed-point steps against the forward model
// (Camera::distort_normalized, so the result is the inverse of exactly the model the ground
// truth uses), and leaves the samples inside a pixel to bilinear interpolation between its
// four corners. For a distortion-free camera all of it is the affine map it is.

#include <vector>

#include <Eigen/Core>

#include <waymark/core/camera.h>

namespace waymark::sim_internal {

class RayGrid {
 public:
  // Blocks are kBlockPx x kBlockPx pixels, block (bx, by) covering pixels u in
  // [bx * kBlockPx, (bx + 1) * kBlockPx) and likewise v.
  static constexpr int kBlockPx = 16;

  explicit RayGrid(const Camera& camera);

  int blocks_x() const { return blocks_x_; }
  int blocks_y() const { return blocks_y_; }

  // Normalised coordinates of block corner (i, j): the pixel position (i * kBlockPx - 0.5,
  // j * kBlockPx - 0.5), for i in 0..blocks_x(), j in 0..blocks_y(). Exact.
  const Eigen::Vector2d& block_corner(int i, int j) const {
    return block_corners_[j * (blocks_x_ + 1) + i];
  }

  // Number of pixel corners per block side, the stride of fill_pixel_corners' output.
  static constexpr int kCornerStride = kBlockPx + 1;

  // Fills the normalised coordinates of the pixel corners (u - 0.5, v - 0.5) of block (bx, by)
  // into `corners` (kCornerStride^2 entries, corner (u, v) at index
  // (v - by * kBlockPx) * kCornerStride + (u - bx * kBlockPx)), refined to < 1e-6 px. Corners
  // beyond the image's last pixel corner are left untouched.
  void fill_pixel_corners(int bx, int by, Eigen::Vector2d* corners) const;

 private:
  // The normalised point whose distorted pixel is `pixel`, from block (bx, by)'s corners.
  Eigen::Vector2d refine(const Eigen::Vector2d& pixel, int bx, int by) const;
  // Fixed-point steps p -= normalized_from_pixel * (distort(p) - pixel) to the tolerance.
  Eigen::Vector2d solve(const Eigen::Vector2d& pixel, Eigen::Vector2d p,
                        const Eigen::Matrix2d& normalized_from_pixel) const;

  const Camera& camera_;
  bool distorted_;
  int blocks_x_;
  int blocks_y_;
  std::vector<Eigen::Vector2d> block_corners_;
};

}  // namespace waymark::sim_internal
