#pragma once
// The image of a checkerboard's true centre, found as the intersection of its two diagonals
// through the extreme inner corners. A perspective view keeps straight lines straight and
// their intersections, so this is the exact image of the centre for any tilt, where the mean
// of the corners drifts toward the near side. Lens distortion bends lines, so with a camera
// the intersection is taken in undistorted coordinates and distorted back.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include <waymark/boards/checkerboard.h>
#include <waymark/core/camera.h>

namespace waymark {

// corners_px in the documented order (checkerboard.h). nullopt when the diagonals are
// (nearly) parallel, which a real view of a board never gives. Throws InvalidArgument when the
// corner count does not match the grid.
std::optional<Eigen::Vector2d> checkerboard_centre_px(
    const CheckerboardGrid& grid, const std::vector<Eigen::Vector2d>& corners_px);
std::optional<Eigen::Vector2d> checkerboard_centre_px(
    const CheckerboardGrid& grid, const std::vector<Eigen::Vector2d>& corners_px,
    const Camera& camera);

}  // namespace waymark
