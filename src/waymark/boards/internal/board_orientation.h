#pragma once
// Puts a recovered corner lattice into the board's printed order, using the colours of the
// squares. The lattice's two axes and their directions are arbitrary; the printed order has
// cols corners along x (to the right as printed), rows along y (down as printed), seen from the
// printed face (so the col direction turned by +90 deg in the image, whose y axis points down,
// is the row direction), and the square between corners 0 and cols+1 is black.
//
// The square colours are read by comparing every square with its neighbours (not with a global
// threshold), so gradients, hot spots and low contrast do not flip them. The same comparison
// rejects lattices whose squares do not alternate: no checkerboard there.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include <waymark/boards/checkerboard.h>
#include <waymark/core/image_view.h>

namespace waymark::internal {

struct OrientedCorners {
  std::vector<Eigen::Vector2d> corners_px;  // printed order, index = row * cols + col
  // More than one printed order fits the colours (a board symmetric under a half or quarter
  // turn); corners_px then holds the one whose rows run most nearly down the image.
  bool ambiguous = false;
};

struct BoardOrientationOptions {
  // Neighbouring squares must differ by at least this many grey levels to count as a vote.
  double min_square_contrast = 5;
  // Fraction of neighbouring-square pairs whose colours must alternate as a checkerboard's do.
  double min_alternation = 0.85;
};

// `lattice_px` holds width x height corners (index = j * width + i) in full-resolution pixels.
std::optional<OrientedCorners> orient_board(const GrayImageView& image,
                                            const std::vector<Eigen::Vector2d>& lattice_px,
                                            int width, int height, const CheckerboardGrid& grid,
                                            const BoardOrientationOptions& options);

}  // namespace waymark::internal
