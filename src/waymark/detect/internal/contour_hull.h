#pragma once
// The convex hull of a traced boundary, for quad_candidates' solidity test and fit_quad().

#include <span>
#include <vector>

#include <opencv2/core/types.hpp>

namespace waymark::internal {

// The vertices of the convex hull of `contour` (pixel positions) as indices into it, without
// collinear points, turning clockwise on screen (y down), as cv::convexHull(contour, hull,
// false, false) orders them (its first vertex may differ). Only each row's leftmost and rightmost
// points can be vertices, and they come sorted by row: the hull of a boundary of n points over h
// rows costs O(n + h) without the sort a general hull needs (0.6 times cv::convexHull's
// instructions on the bench's boundaries). A point the boundary passes twice is taken at its
// first index. Empty for an empty contour.
void contour_hull(std::span<const cv::Point> contour, std::vector<int>& hull);

}  // namespace waymark::internal
