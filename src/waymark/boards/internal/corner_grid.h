#pragma once
// Recovers the lattice of a checkerboard from candidate corners by growing it from seeds:
// a seed and its two nearest neighbours of opposite polarity define the two grid directions,
// then every grid node predicts its missing neighbours (linear extrapolation along a grid line,
// or the parallelogram rule from a neighbouring line) and takes the nearest candidate of
// opposite polarity within a tolerance. This follows the grow-by-prediction scheme of Geiger et
// al., "Automatic camera and range sensor calibration using a single shot", ICRA 2012, with a
// local prediction instead of their energy, which keeps each growth O(corners).

#include <optional>
#include <vector>

#include <Eigen/Core>

#include <waymark/boards/checkerboard.h>
#include <waymark/boards/internal/saddle_candidates.h>

namespace waymark::internal {

struct CornerGrid {
  int width = 0;   // nodes along the grid's first axis (arbitrary with respect to the board)
  int height = 0;  // nodes along the second axis
  // Node positions in the candidates' pixels, index = j * width + i.
  std::vector<Eigen::Vector2d> positions_px;
  // True where no candidate was found and the position was predicted from the neighbours.
  std::vector<bool> predicted;
};

struct CornerGridOptions {
  int max_seeds = 100;          // seeds tried before giving up
  double tolerance = 0.3;       // search radius as a fraction of the local grid step
  int max_missing_corners = 0;  // nodes that may be filled in by prediction
};

// A complete grid of exactly grid.cols x grid.rows nodes (in either axis order), or nullopt.
// A lattice that grew larger than the board yields its best board-sized window; whether it is
// in truth a larger board is decided by the square colours (board_orientation.h).
std::optional<CornerGrid> find_corner_grid(const std::vector<SaddleCandidate>& candidates,
                                           int image_width, int image_height,
                                           const CheckerboardGrid& grid,
                                           const CornerGridOptions& options);

}  // namespace waymark::internal
