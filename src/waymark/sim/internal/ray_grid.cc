#include <waymark/sim/internal/ray_grid.h>

#include <algorithm>

#include <Eigen/LU>

namespace waymark::sim_internal {
namespace {

// Fixed-point refinement stops below this residual of the forward model, px.
constexpr double kTolerancePx = 1e-7;
constexpr int kMaxSteps = 12;

}  // namespace

RayGrid::RayGrid(const Camera& camera)
    : camera_(camera),
      distorted_(!camera.distortion().is_zero()),
      blocks_x_((camera.width_px() + kBlockPx - 1) / kBlockPx),
      blocks_y_((camera.height_px() + kBlockPx - 1) / kBlockPx) {
  block_corners_.resize(static_cast<std::size_t>(blocks_x_ + 1) * (blocks_y_ + 1));
  for (int j = 0; j <= blocks_y_; ++j) {
    for (int i = 0; i <= blocks_x_; ++i) {
      block_corners_[j * (blocks_x_ + 1) + i] =
          camera_.undistort_to_normalized(Eigen::Vector2d(i * kBlockPx - 0.5, j * kBlockPx - 0.5));
    }
  }
}

Eigen::Vector2d RayGrid::refine(const Eigen::Vector2d& pixel, int bx, int by) const {
  // Bilinear guess from the block's exact corners; the same bilinear patch's derivative
  // stands in for the inverse Jacobian of the lens model. It is off by O(block size x lens
  // curvature), a few percent at most, so each step gains about two digits.
  const double fx = (pixel.x() + 0.5) / kBlockPx - bx;
  const double fy = (pixel.y() + 0.5) / kBlockPx - by;
  const Eigen::Vector2d& c00 = block_corner(bx, by);
  const Eigen::Vector2d& c10 = block_corner(bx + 1, by);
  const Eigen::Vector2d& c01 = block_corner(bx, by + 1);
  const Eigen::Vector2d& c11 = block_corner(bx + 1, by + 1);
  const Eigen::Vector2d guess =
      (1 - fy) * ((1 - fx) * c00 + fx * c10) + fy * ((1 - fx) * c01 + fx * c11);
  Eigen::Matrix2d normalized_from_pixel;
  normalized_from_pixel.col(0) = ((1 - fy) * (c10 - c00) + fy * (c11 - c01)) / kBlockPx;
  normalized_from_pixel.col(1) = ((1 - fx) * (c01 - c00) + fx * (c11 - c10)) / kBlockPx;
  return solve(pixel, guess, normalized_from_pixel);
}

Eigen::Vector2d RayGrid::solve(const Eigen::Vector2d& pixel, Eigen::Vector2d p,
                               const Eigen::Matrix2d& normalized_from_pixel) const {
  for (int step = 0; step < kMaxSteps; ++step) {
    const Eigen::Vector2d residual_px = camera_.distort_normalized(p) - pixel;
    if (residual_px.squaredNorm() < kTolerancePx * kTolerancePx) break;
    p -= normalized_from_pixel * residual_px;
  }
  return p;
}

void RayGrid::fill_pixel_corners(int bx, int by, Eigen::Vector2d* corners) const {
  const int u_begin = bx * kBlockPx;
  const int v_begin = by * kBlockPx;
  const int u_end = std::min(u_begin + kBlockPx, camera_.width_px());
  const int v_end = std::min(v_begin + kBlockPx, camera_.height_px());
  for (int v = v_begin; v <= v_end; ++v) {
    Eigen::Vector2d* row = corners + (v - v_begin) * kCornerStride;
    for (int u = u_begin; u <= u_end; ++u) {
      const Eigen::Vector2d pixel(u - 0.5, v - 0.5);
      Eigen::Vector2d& out = row[u - u_begin];
      if (!distorted_) {
        out = {(pixel.x() - camera_.cx_px()) / camera_.fx_px(),
               (pixel.y() - camera_.cy_px()) / camera_.fy_px()};
      } else if (u == u_begin || v == v_begin) {
        out = refine(pixel, bx, by);
      } else {
        // From the three solved neighbours one pixel away: their parallelogram guesses this
        // corner to ~1e-3 px and their differences are the inverse Jacobian to ~1e-3, so two
        // steps reach the tolerance where the block patch needs five.
        const Eigen::Vector2d& left = row[u - u_begin - 1];
        const Eigen::Vector2d& up = row[u - u_begin - kCornerStride];
        const Eigen::Vector2d& up_left = row[u - u_begin - kCornerStride - 1];
        Eigen::Matrix2d normalized_from_pixel;
        normalized_from_pixel.col(0) = up - up_left;
        normalized_from_pixel.col(1) = left - up_left;
        out = solve(pixel, left + up - up_left, normalized_from_pixel);
      }
    }
  }
}

}  // namespace waymark::sim_internal
