#include <waymark/sim/internal/ray_grid.h>

#include <vector>

#include <gtest/gtest.h>

namespace waymark::sim_internal {
namespace {

Camera strong_lens_camera() {
  Distortion d;
  d.k1 = -0.35;
  d.k2 = 0.12;
  d.p1 = 0.002;
  d.p2 = -0.001;
  d.k3 = -0.02;
  return Camera(420, 415, 203.7, 148.2, 400, 300, d);
}

// Every pixel corner the renderer traces from must map back onto its pixel through
// Camera::distort_normalized (the model Camera::project uses for the ground truth), and agree
// with Camera::undistort_to_normalized.
TEST(RayGrid, PixelCornersInvertTheCameraModel) {
  const Camera camera = strong_lens_camera();
  const RayGrid grid(camera);
  ASSERT_EQ(grid.blocks_x(), 25);
  ASSERT_EQ(grid.blocks_y(), 19);  // 300 / 16 rounded up: the last block is partial
  std::vector<Eigen::Vector2d> corners(RayGrid::kCornerStride * RayGrid::kCornerStride);
  double worst_px = 0;
  for (const auto& [bx, by] :
       {std::pair{0, 0}, std::pair{24, 18}, std::pair{12, 9}, std::pair{24, 0}, std::pair{0, 18}}) {
    grid.fill_pixel_corners(bx, by, corners.data());
    const int u_end = std::min((bx + 1) * RayGrid::kBlockPx, camera.width_px());
    const int v_end = std::min((by + 1) * RayGrid::kBlockPx, camera.height_px());
    for (int v = by * RayGrid::kBlockPx; v <= v_end; ++v) {
      for (int u = bx * RayGrid::kBlockPx; u <= u_end; ++u) {
        const Eigen::Vector2d pixel(u - 0.5, v - 0.5);
        const Eigen::Vector2d& n = corners[(v - by * RayGrid::kBlockPx) * RayGrid::kCornerStride +
                                           (u - bx * RayGrid::kBlockPx)];
        worst_px = std::max(worst_px, (camera.distort_normalized(n) - pixel).norm());
        const Eigen::Vector2d reference = camera.undistort_to_normalized(pixel);
        EXPECT_LT((n - reference).norm() * camera.fx_px(), 1e-6) << u << "," << v;
      }
    }
  }
  EXPECT_LT(worst_px, 1e-6);
}

// Inside a pixel the renderer blends the four corners bilinearly; at the pixel centre, where
// that departs most, it stays within 1e-3 px of the lens even for this strong one.
TEST(RayGrid, BilinearBlendInsideAPixelFollowsTheLens) {
  const Camera camera = strong_lens_camera();
  const RayGrid grid(camera);
  std::vector<Eigen::Vector2d> corners(RayGrid::kCornerStride * RayGrid::kCornerStride);
  grid.fill_pixel_corners(0, 0, corners.data());  // the image corner: the strongest bending
  double worst_px = 0;
  for (int v = 0; v < RayGrid::kBlockPx; ++v) {
    for (int u = 0; u < RayGrid::kBlockPx; ++u) {
      const auto at = [&](int du, int dv) {
        return corners[(v + dv) * RayGrid::kCornerStride + u + du];
      };
      const Eigen::Vector2d blended = 0.25 * (at(0, 0) + at(1, 0) + at(0, 1) + at(1, 1));
      worst_px =
          std::max(worst_px, (camera.distort_normalized(blended) - Eigen::Vector2d(u, v)).norm());
    }
  }
  EXPECT_LT(worst_px, 1e-3);
  EXPECT_GT(worst_px, 0);  // the lens does bend: the check is not vacuous
}

TEST(RayGrid, PinholeCornersAreTheAffineMap) {
  const Camera camera(300, 310, 159.3, 121.6, 320, 240);
  const RayGrid grid(camera);
  std::vector<Eigen::Vector2d> corners(RayGrid::kCornerStride * RayGrid::kCornerStride);
  grid.fill_pixel_corners(3, 2, corners.data());
  // Corner (u, v) = (48 + 5, 32 + 7) is the pixel position (52.5, 38.5).
  const Eigen::Vector2d n = corners[7 * RayGrid::kCornerStride + 5];
  EXPECT_DOUBLE_EQ(n.x(), (52.5 - 159.3) / 300);
  EXPECT_DOUBLE_EQ(n.y(), (38.5 - 121.6) / 310);
}

}  // namespace
}  // namespace waymark::sim_internal
