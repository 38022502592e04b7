#pragma once
// Fits a quadrilateral to the boundary of a dark or light blob, from the LINES of its four sides
// rather than from its corner points, so that a side or corner partly covered by something in
// front of the marker still yields the true corners.

#include <array>
#include <optional>
#include <span>

#include <Eigen/Core>
#include <opencv2/core/types.hpp>

namespace waymark::internal {

using Quad = std::array<Eigen::Vector2d, 4>;

// The quad of a closed boundary (a contour of boundary pixel centres, in order) whose convex hull
// is `hull`: indices into `contour`, as contour_hull() gives them (the caller has them already
// from its solidity test). The boundary is cut into four runs at the
// corners of the largest quadrilateral inscribed in that hull; each run's line is found robustly
// (of the candidate lines through two of the run's points, the one with the most points within
// 1 px wins, unless on a run of 32 points or more another's points lie clearly closer to it, each
// point within 1 px scoring 1 - d^2, by 5 %; then a least-squares refit on those), which ignores
// the part of a side bitten by an occluder or bulged by a dark blob touching it (at a corner a
// line slanting onto the blob's edge can reach as many points as the side's own line);
// neighbouring lines are intersected. The corners come clockwise on screen (y down), starting
// anywhere. nullopt when the shape is no convex quad with sides of at least `min_side_px`.
std::optional<Quad> fit_quad(std::span<const cv::Point> contour, std::span<const int> hull,
                             double min_side_px);

// Twice the signed area (positive = clockwise on screen, image y pointing down).
double signed_area2(const Quad& quad);

}  // namespace waymark::internal
