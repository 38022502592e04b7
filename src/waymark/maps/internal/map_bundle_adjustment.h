#pragma once
// Step 3 of maps/map_builder.h: the bundle adjustment of every posed view and placed marker
// over the observations in use, with Ceres, and the covariance of the markers' positions.

#include <vector>

#include <Eigen/Core>

#include <waymark/maps/internal/map_build_problem.h>

namespace waymark::internal {

struct MapAdjustment {
  // With covariance: per marker (BuildProblem::markers' order) the covariance of its centre in
  // the map frame for a corner noise of 1 px per coordinate, m^2 (scale by sigma^2); zero for
  // the anchor and for markers not in use. Empty when Ceres could not compute it (a rank-
  // deficient problem), which the caller reports as every marker poorly constrained.
  std::vector<Eigen::Matrix3d> position_covariance_m2_per_px2;
};

// Refines problem's view and marker poses in place (the anchor held fixed), each observation's
// 8 residuals under a Huber loss of scale huber_px (an RMS per coordinate, pixels).
MapAdjustment adjust_map(BuildProblem& problem, double huber_px, bool with_covariance);

}  // namespace waymark::internal
