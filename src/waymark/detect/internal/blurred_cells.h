#pragma once
// Reading the cells of a small marker through blur. With cells of 2 to 4 px, a soft focus of
// sigma 1 px or more spreads every cell into its neighbours: an isolated white cell among black
// ones stays far below the white of the quiet zone, a black border cell next to it lighter than
// black, and one threshold between the two reads many cells wrong or too near to trust
// (OpenCV's ChArUco tutorial photos, bench/markers' charuco scenes). The blur is the same for
// every cell, though, so it can be fitted together with the cells' colours: each cell's grey is
//   black(x, y) + (white(x, y) - black(x, y)) * sum over its 3x3 neighbours of k(dx, dy) * colour,
// colour 1 for white, with the separable kernel k = [leak, 1 - 2 leak, leak] along each grid axis
// and black, white planes over the grid.

#include <cstdint>
#include <optional>
#include <vector>

#include <waymark/detect/internal/cell_sampling.h>
#include <waymark/detect/internal/grey_levels.h>
#include <waymark/markers/family.h>

namespace waymark::internal {

struct BlurredCells {
  // Colour of every grid cell, row-major (cells() x cells()): the reference cells as printed, the
  // data (and kEither) cells as read.
  std::vector<bool> white;
  // The fitted levels: the black and white the print would show without blur.
  GreyLevels levels;
  double leak = 0;
  // The Gaussian blur (sigma, cells) whose share of a neighbouring cell at a cell's centre is the
  // leak: a start for the pattern fit.
  double blur_sigma_cells = 0;
  // Root mean square of the model's residual over the grid's cells, grey levels.
  double rms_grey = 0;
  // Over the cells read: the least distance of a cell's own best-fitting colour (0..1, given its
  // neighbours) from 0.5, times the contrast at the marker's centre (grey levels), and how many
  // lie within kUncertainBlurredFraction of 0.5 (read as erasures by the caller).
  double margin_grey = 0;
  int uncertain = 0;

  bool is_white(MarkerCell cell, int cells) const {
    return white[static_cast<std::size_t>(cell.y * cells + cell.x)];
  }
};

// Fits colours, leak and levels to `greys` (sampled with the quiet ring: every neighbour of a grid
// cell must be known or read). `start_white` is a first reading of every grid cell (row-major);
// only the data and kEither cells are changed. nullopt when the family's print has no quiet ring
// (the outer cells' outside neighbours are unknown), the fit is degenerate, or the model leaves
// residuals above a tenth of the contrast (no blurred pattern of this grid explains the cells).
std::optional<BlurredCells> read_blurred_cells(const CellGreys& greys, const MarkerFamily& family,
                                               const std::vector<bool>& start_white);

}  // namespace waymark::internal
