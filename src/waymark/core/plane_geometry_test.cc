#include <waymark/core/plane_geometry.h>

#include <array>
#include <vector>

#include <gtest/gtest.h>

namespace waymark {
namespace {

TEST(PlaneGeometry, CrossIsPositiveForACounterClockwiseTurn) {
  EXPECT_EQ(cross2({1, 0}, {0, 1}), 1.0);
  EXPECT_EQ(cross2({0, 1}, {1, 0}), -1.0);
  EXPECT_EQ(cross2({2, 3}, {4, 6}), 0.0);
}

TEST(PlaneGeometry, SignedAreaOfPolygons) {
  // A 2 x 3 rectangle, counter-clockwise in x-right y-up axes, then the other way round.
  const std::array<Eigen::Vector2d, 4> rectangle = {Eigen::Vector2d(0, 0), Eigen::Vector2d(2, 0),
                                                    Eigen::Vector2d(2, 3), Eigen::Vector2d(0, 3)};
  EXPECT_DOUBLE_EQ(signed_polygon_area(rectangle), 6.0);
  const std::array<Eigen::Vector2d, 4> reversed = {rectangle[3], rectangle[2], rectangle[1],
                                                   rectangle[0]};
  EXPECT_DOUBLE_EQ(signed_polygon_area(reversed), -6.0);
  // A triangle away from the origin, and an L-shaped (non-convex) hexagon of area 3.
  const std::vector<Eigen::Vector2d> triangle = {{10, 10}, {14, 10}, {10, 13}};
  EXPECT_DOUBLE_EQ(signed_polygon_area(triangle), 6.0);
  const std::vector<Eigen::Vector2d> ell = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  EXPECT_DOUBLE_EQ(signed_polygon_area(ell), 3.0);
}

}  // namespace
}  // namespace waymark
