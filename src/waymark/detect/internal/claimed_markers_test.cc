#include <waymark/detect/internal/claimed_markers.h>

#include <cmath>

#include <gtest/gtest.h>

#include <waymark/markers/family.h>

namespace waymark::internal {
namespace {

// A marker's grid of `cells` cells mapped to the image at `cell_px` px per cell from (x0, y0):
// grid (u, v) -> pixel (x0 + u * cell_px, y0 + v * cell_px).
Homography axis_aligned(double x0, double y0, double cell_px) {
  Eigen::Matrix3d m;
  m << cell_px, 0, x0, 0, cell_px, y0, 0, 0, 1;
  return Homography(m);
}

// The square of side `side_px` centred on grid point (u, v) of axis_aligned(x0, y0, cell_px).
Quad square_at(double x0, double y0, double cell_px, double u, double v, double side_px) {
  const double cx = x0 + u * cell_px;
  const double cy = y0 + v * cell_px;
  const double h = 0.5 * side_px;
  return {Eigen::Vector2d(cx - h, cy - h), Eigen::Vector2d(cx + h, cy - h),
          Eigen::Vector2d(cx + h, cy + h), Eigen::Vector2d(cx - h, cy + h)};
}

TEST(ClaimedMarkers, CoversQuadsOnTheDataAndWhiteCellsOfAMarkerRead) {
  // tagStandard41h12: 9 cells, data on the outer ring and the inner 3x3, a black ring at 1 and
  // 7, a white ring at 2 and 6.
  const MarkerFamily& family = marker_family("apriltag_41h12");
  ASSERT_EQ(family.grid_cells(), 9);
  ASSERT_EQ(family.cell_kind(MarkerCell{4, 4}), MarkerCellKind::kData);
  ASSERT_EQ(family.cell_kind(MarkerCell{2, 4}), MarkerCellKind::kWhite);
  ASSERT_EQ(family.cell_kind(MarkerCell{1, 4}), MarkerCellKind::kBlack);
  ClaimedMarkers claimed;
  EXPECT_TRUE(claimed.empty());
  claimed.add(family, axis_aligned(100, 50, 6));
  EXPECT_FALSE(claimed.empty());
  // A group of inner data cells, a white cell of the ring, a data cell of the outer ring.
  EXPECT_TRUE(claimed.covers(square_at(100, 50, 6, 4.5, 4.5, 10)));
  EXPECT_TRUE(claimed.covers(square_at(100, 50, 6, 2.5, 4.5, 5)));
  EXPECT_TRUE(claimed.covers(square_at(100, 50, 6, 0.5, 0.5, 5)));
  // Centred on the black ring: left to be read.
  EXPECT_FALSE(claimed.covers(square_at(100, 50, 6, 1.5, 4.5, 5)));
  // Reaching out of the grid (the marker's own outline and larger), or elsewhere in the image.
  EXPECT_FALSE(claimed.covers(square_at(100, 50, 6, 4.5, 4.5, 54)));
  EXPECT_FALSE(claimed.covers(square_at(100, 50, 6, 0.5, 0.5, 8)));
  EXPECT_FALSE(claimed.covers(square_at(100, 50, 6, 20, 4.5, 5)));
}

TEST(ClaimedMarkers, LeavesTheCentreOfACustom48h12ForANestedTag) {
  // tagCustom48h12's centre 2x2 cells are black: where a recursive layout prints a smaller tag.
  const MarkerFamily& family = marker_family("apriltag_custom48h12");
  ASSERT_EQ(family.grid_cells(), 10);
  ASSERT_EQ(family.cell_kind(MarkerCell{4, 4}), MarkerCellKind::kBlack);
  ClaimedMarkers claimed;
  claimed.add(family, axis_aligned(10, 10, 8));
  EXPECT_FALSE(claimed.covers(square_at(10, 10, 8, 5, 5, 12)));
  EXPECT_TRUE(claimed.covers(square_at(10, 10, 8, 3.5, 3.5, 6)));
}

TEST(ClaimedMarkers, FollowsTheGridNotItsBoundingBox) {
  // A marker turned 45 degrees (and seen slightly obliquely): its bounding box's corners lie
  // outside its grid.
  const MarkerFamily& family = marker_family("apriltag_36h11");
  const int cells = family.grid_cells();
  const double c = 6 * std::cos(M_PI / 4);
  Eigen::Matrix3d m;
  m << c, -c, 300, c, c, 100, 0.0005, 0.0002, 1;
  const Homography grid_to_image(m);
  ClaimedMarkers claimed;
  claimed.add(family, grid_to_image);
  auto square_around = [](const Eigen::Vector2d& centre, double h) {
    return Quad{centre + Eigen::Vector2d(-h, -h), centre + Eigen::Vector2d(h, -h),
                centre + Eigen::Vector2d(h, h), centre + Eigen::Vector2d(-h, h)};
  };
  ASSERT_EQ(family.cell_kind(MarkerCell{cells / 2, cells / 2}), MarkerCellKind::kData);
  EXPECT_TRUE(claimed.covers(
      square_around(grid_to_image.map(Eigen::Vector2d(0.5 * cells, 0.5 * cells)), 3)));
  // Near the bounding box's top-left corner: left of the grid's top corner and above its left one.
  const Quad corners = grid_to_image.map_square(cells);
  Eigen::Vector2d box_min = corners[0];
  for (const Eigen::Vector2d& p : corners) box_min = box_min.cwiseMin(p);
  EXPECT_FALSE(claimed.covers(square_around(box_min + Eigen::Vector2d(4, 4), 2)));
}

}  // namespace
}  // namespace waymark::internal
