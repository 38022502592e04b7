#pragma once
// Finds a checkerboard of a known inner-corner grid in a grayscale image and returns its inner
// corners to sub-pixel accuracy in the board's printed order.
//
// Method (each stage in boards/internal/):
//  1. Candidates. On a 2x2 area-averaged pyramid, lightly smoothed, the saddle response
//     -det(Hessian) picks local maxima that pass a ring test for an X-junction (four quadrants,
//     opposite ones equal): saddle_candidates.h, x_junction.h.
//  2. Lattice. From the strongest candidates as seeds, a lattice is grown by predicting each
//     neighbour and taking the nearest candidate of opposite polarity; its best window of the
//     requested size must be complete (corner_grid.h).
//  3. Sub-pixel. Every corner is refined at full resolution by a gradient-weighted fit of the
//     edge lines through it (Foerstner & Guelch 1987), in a window sized to the local square,
//     with the window's mean gradient (uneven lighting) removed (corner_refinement.h).
//  4. Order. The square colours decide the printed order, reject lattices whose squares do
//     not alternate, and reject larger boards, whose squares go on alternating beyond the
//     requested grid (board_orientation.h).
// Pyramid levels are tried in the order 1 (half size), 0 (full size, for small squares), 2, 3...
// and the first level that yields a board wins; with no board in view each level rejects
// quickly once too few candidates or no lattice is found.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include <waymark/boards/checkerboard.h>
#include <waymark/core/image_view.h>

namespace waymark {

struct CheckerboardDetectorOptions {
  // Least contrast (grey levels, mean of the bright quadrants minus mean of the dark ones,
  // measured close to the corner) a corner needs to become a candidate. Lower it for very
  // low-contrast or dim images; raise it to ignore faint texture and run faster. Default 12.
  double min_corner_contrast = 12;
  // Coarsest pyramid level searched (level n is 2^n times smaller). Boards with very large or
  // very blurred squares are found on coarse levels; 0 searches full resolution only. 0..6,
  // default 3.
  int coarsest_level = 3;
  // Search the full-resolution level, which finds squares down to 8 px but costs as much
  // as all other levels together. Turn off when squares are always 16 px or larger and speed
  // matters. Default true.
  bool search_full_resolution = true;
  // Candidates kept per level, strongest first; 0 means 8 x corner count + 200. Twice as many
  // saddle maxima are ring-tested. Raise it for a small board in a heavily textured scene (at
  // some cost in speed). Default 0.
  int max_candidates = 0;
  // Seeds tried per level before the level gives up. Raise it in very cluttered scenes (at the
  // cost of a slower reject when no board is in view). Default 60.
  int max_seeds = 60;
  // Radius, as a fraction of the local square side, within which a predicted neighbour corner
  // is looked for. Raise it for strong lens distortion; lower it to avoid linking texture.
  // 0.05..0.5, default 0.3.
  double grid_tolerance = 0.3;
  // Inner corners that may be missing among the candidates (hidden by a glare spot, say) and
  // are then taken from their neighbours' prediction and refined like the others. Default 2.
  int max_missing_corners = 2;
  // Largest half-width (pixels) of the sub-pixel refinement window; the window is otherwise
  // 0.4 times the local square side. Larger windows average more noise on big, blurred
  // squares; smaller ones are faster. 2..32, default 10.
  int max_refinement_half_window_px = 10;
  // Fraction of neighbouring-square pairs that must alternate in colour like a checkerboard's.
  // Lower it for boards with strong glare; raise it against false boards. 0.5..1, default 0.85.
  double min_square_alternation = 0.85;

  // Throws InvalidArgument naming the first field out of range.
  void validate() const;
};

struct CheckerboardDetection {
  CheckerboardGrid grid;  // the grid asked for
  // All grid.cols * grid.rows inner corners in full-resolution pixels ((0,0) = centre of the
  // top-left pixel), index = row * cols + col in the printed order: row by row from the
  // top-left inner corner of the board printed with a black top-left square (the order of
  // Checkerboard::corners_in_board()).
  std::vector<Eigen::Vector2d> corners_px;
  // One per corner, in [0, 1]: the X-junction contrast around the refined corner divided by
  // 255 (0 = flat, 1 = black on white at full range). Below about 0.05 the corner is barely
  // above the noise of typical cameras and its position is less trustworthy.
  std::vector<double> corner_quality;
  // The board looks the same after a half (or, for square grids, a quarter) turn, so the
  // printed order cannot be told from the image: corners_px then holds the order whose rows
  // run most nearly down the image. Never set for grids with grid.orientation_unique().
  bool orientation_ambiguous = false;
};

class CheckerboardDetector {
 public:
  // Throws InvalidArgument for an invalid grid or options.
  explicit CheckerboardDetector(CheckerboardGrid grid, CheckerboardDetectorOptions options = {});

  // The board in `image`, or nullopt when no complete board of this grid is in view (a
  // partial board or one of another size is no board). Throws InvalidArgument for an empty
  // image. Reentrant: may be called from several threads on one detector.
  std::optional<CheckerboardDetection> detect(const GrayImageView& image) const;

  const CheckerboardGrid& grid() const { return grid_; }
  const CheckerboardDetectorOptions& options() const { return options_; }

 private:
  CheckerboardGrid grid_;
  CheckerboardDetectorOptions options_;
};

}  // namespace waymark
