#pragma once
// Compares a method's corners with the renderer's ground truth. Peers report the lattice in
// their own order (OpenCV may start at any end, mrgingham at the top-left in the image), so the
// scorer tries every symmetry of the grid that keeps its shape and keeps the best one.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include <waymark/boards/checkerboard.h>

namespace waymark::bench {

struct Score {
  // Every corner within the tolerance of its true position under the best symmetry.
  bool correct = false;
  // The best symmetry is the identity: the corners came out in the board's printed order.
  bool printed_order = false;
  // Per-corner distance to the truth under the best symmetry, in the truth's order (px).
  std::vector<double> errors_px;
  // Mean signed (detected - truth) offset under the best symmetry (px): a method whose pixel
  // convention differs from (0,0) = centre of the top-left pixel shows a constant offset here.
  Eigen::Vector2d mean_offset_px = Eigen::Vector2d::Zero();
};

// `detected` must hold grid.corner_count() corners laid out row by row (rows of grid.cols), as
// every method reports them; a wrong count is scored as not correct. `truth_px` is in the
// printed order (index = row * cols + col). `tolerance_px` is the largest corner error a correct
// detection may have.
Score score_detection(const CheckerboardGrid& grid, const std::vector<Eigen::Vector2d>& detected,
                      const std::vector<Eigen::Vector2d>& truth_px, double tolerance_px);

}  // namespace waymark::bench
