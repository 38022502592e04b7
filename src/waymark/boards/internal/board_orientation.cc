#include <waymark/boards/internal/board_orientation.h>

#include <algorithm>
#include <array>
#include <cmath>

#include <waymark/core/bilinear.h>

namespace waymark::internal {
namespace {

// A board of the right size is surrounded by its margin: squares there alternate at random at
// best. When along one side (of at least kMinBeyondPairs visible pairs) more than this
// fraction alternates, with at least kMinBeyondContrast of the board's own contrast, the
// checkerboard continues there: a larger board.
constexpr double kMaxBeyondAlternation = 0.75;
constexpr double kMinBeyondContrast = 0.5;
constexpr int kMinBeyondPairs = 2;

class Lattice {
 public:
  Lattice(const std::vector<Eigen::Vector2d>& px, int width, int height)
      : px_(px), width_(width), height_(height) {}

  Eigen::Vector2d at(int i, int j) const { return px_[j * width_ + i]; }

  // Corners outside the lattice are extrapolated linearly from the outermost step: the outer
  // ring of squares has no inner corners on its far side.
  Eigen::Vector2d extended(int i, int j) const {
    const int ci = std::clamp(i, 0, width_ - 1), cj = std::clamp(j, 0, height_ - 1);
    Eigen::Vector2d p = at(ci, cj);
    if (i < ci) p += (ci - i) * (at(ci, cj) - at(ci + 1, cj));
    if (i > ci) p += (i - ci) * (at(ci, cj) - at(ci - 1, cj));
    if (j < cj) p += (cj - j) * (at(ci, cj) - at(ci, cj + 1));
    if (j > cj) p += (j - cj) * (at(ci, cj) - at(ci, cj - 1));
    return p;
  }

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  const std::vector<Eigen::Vector2d>& px_;
  int width_, height_;
};

// Mean grey of the square between extended corners (i, j) and (i + 1, j + 1): its centre and
// four points 40% of the way to its corners, away from the blurred edges. Negative when a
// sample leaves the image.
double square_grey(const GrayImageView& image, const Lattice& lattice, int i, int j) {
  const std::array<Eigen::Vector2d, 4> corners = {
      lattice.extended(i, j), lattice.extended(i + 1, j), lattice.extended(i, j + 1),
      lattice.extended(i + 1, j + 1)};
  const Eigen::Vector2d centre = 0.25 * (corners[0] + corners[1] + corners[2] + corners[3]);
  double sum = 0;
  for (int k = -1; k < 4; ++k) {
    const Eigen::Vector2d p = k < 0 ? centre : centre + 0.4 * (corners[k] - centre);
    if (!inside_for_bilinear(image, p.x(), p.y())) return -1;
    sum += sample_bilinear(image, p.x(), p.y());
  }
  return sum / 5;
}

// Votes of neighbouring squares on whether the even-parity square of each pair is the darker.
struct ColourVotes {
  int pairs = 0;
  int even_darker = 0;
  int even_lighter = 0;
  double even_minus_odd_sum = 0;  // grey levels

  void add(double even_minus_odd, double min_contrast) {
    ++pairs;
    even_minus_odd_sum += even_minus_odd;
    if (even_minus_odd <= -min_contrast) ++even_darker;
    if (even_minus_odd >= min_contrast) ++even_lighter;
  }
};

// Square greys for lattice squares (a, b), a in [-2, width], b in [-2, height]: the inner
// squares, the board's outer ring (a or b = -1 or width - 1 / height - 1) and the ring beyond
// it, which is margin or background on a board of the right size. Square (a, b) lies between
// extended corners (a, b) and (a + 1, b + 1).
class SquareGreys {
 public:
  SquareGreys(const GrayImageView& image, const Lattice& lattice)
      : width_(lattice.width() + 3), height_(lattice.height() + 3) {
    grey_.resize(static_cast<std::size_t>(width_) * height_);
    for (int b = -2; b <= lattice.height(); ++b) {
      for (int a = -2; a <= lattice.width(); ++a) {
        grey_[(b + 2) * width_ + a + 2] = square_grey(image, lattice, a, b);
      }
    }
  }
  // Negative when the square leaves the image.
  double at(int a, int b) const { return grey_[(b + 2) * width_ + a + 2]; }

  // Votes of the pairs (a, b)-(a + da, b + db) for (a, b) on a segment of squares.
  void vote(int a, int b, int da, int db, int steps, double min_contrast,
            ColourVotes* votes) const {
    for (int s = 0; s < steps; ++s, a += da, b += db) {
      const double g = at(a, b), n = at(a + da, b + db);
      if (g < 0 || n < 0) continue;
      votes->add(((a + b) % 2 + 2) % 2 == 0 ? g - n : n - g, min_contrast);
    }
  }

 private:
  int width_, height_;
  std::vector<double> grey_;
};

// Which squares are black: +1 when the square at lattice (0,0)-(1,1) (even parity) is black,
// -1 when it is white, 0 when the squares do not alternate like a checkerboard's, or when
// they keep alternating beyond one side of the board (a larger board than the one asked for).
int even_squares_black(const GrayImageView& image, const Lattice& lattice,
                       const BoardOrientationOptions& options) {
  const SquareGreys greys(image, lattice);
  const int w = lattice.width(), h = lattice.height();
  const double min_contrast = options.min_square_contrast;
  ColourVotes board;
  // Every horizontal and vertical pair among squares a in [-1, w - 1], b in [-1, h - 1].
  for (int b = -1; b <= h - 1; ++b) greys.vote(-1, b, 1, 0, w, min_contrast, &board);
  for (int a = -1; a <= w - 1; ++a) greys.vote(a, -1, 0, 1, h, min_contrast, &board);
  if (board.pairs == 0) return 0;
  int even_black = 0;
  if (board.even_darker >= options.min_alternation * board.pairs) even_black = 1;
  if (board.even_lighter >= options.min_alternation * board.pairs) even_black = -1;
  if (even_black == 0) return 0;

  // The four rows of squares just beyond the board's outer ring, one side at a time.
  ColourVotes sides[4];
  greys.vote(-1, -2, 1, 0, w, min_contrast, &sides[0]);
  greys.vote(-1, h, 1, 0, w, min_contrast, &sides[1]);
  greys.vote(-2, -1, 0, 1, h, min_contrast, &sides[2]);
  greys.vote(w, -1, 0, 1, h, min_contrast, &sides[3]);
  // The mean contrast between neighbours on the board, signed so that the board's is positive.
  const double board_contrast = -even_black * board.even_minus_odd_sum / board.pairs;
  for (const ColourVotes& side : sides) {
    if (side.pairs < kMinBeyondPairs) continue;
    const int continuing = even_black > 0 ? side.even_darker : side.even_lighter;
    const double side_contrast = -even_black * side.even_minus_odd_sum / side.pairs;
    if (continuing >= kMaxBeyondAlternation * side.pairs &&
        side_contrast >= kMinBeyondContrast * board_contrast) {
      return 0;
    }
  }
  return even_black;
}

// One candidate printed order: lattice (i, j) of printed corner (col, row).
struct Placement {
  bool swap = false;  // printed cols run along the lattice's j axis
  bool flip_i = false, flip_j = false;

  std::array<int, 2> lattice_of(int col, int row, const Lattice& lattice) const {
    int i = swap ? row : col, j = swap ? col : row;
    if (flip_i) i = lattice.width() - 1 - i;
    if (flip_j) j = lattice.height() - 1 - j;
    return {i, j};
  }
  Eigen::Vector2d px(int col, int row, const Lattice& lattice) const {
    const auto [i, j] = lattice_of(col, row, lattice);
    return lattice.at(i, j);
  }
};

}  // namespace

std::optional<OrientedCorners> orient_board(const GrayImageView& image,
                                            const std::vector<Eigen::Vector2d>& lattice_px,
                                            int width, int height, const CheckerboardGrid& grid,
                                            const BoardOrientationOptions& options) {
  const Lattice lattice(lattice_px, width, height);
  const int even_black = even_squares_black(image, lattice, options);
  if (even_black == 0) return std::nullopt;

  std::optional<Placement> chosen;
  double chosen_downness = 0;
  int fitting = 0;
  for (const bool swap : {false, true}) {
    if ((swap ? height : width) != grid.cols || (swap ? width : height) != grid.rows) continue;
    for (const bool flip_i : {false, true}) {
      for (const bool flip_j : {false, true}) {
        const Placement placement{swap, flip_i, flip_j};
        const Eigen::Vector2d origin = placement.px(0, 0, lattice);
        const Eigen::Vector2d along_cols = placement.px(grid.cols - 1, 0, lattice) - origin;
        const Eigen::Vector2d along_rows = placement.px(0, grid.rows - 1, lattice) - origin;
        // Seen from the printed face: a positive turn (image y down) from cols to rows.
        if (along_cols.x() * along_rows.y() - along_cols.y() * along_rows.x() <= 0) continue;
        // The printed square between corners (0,0) and (1,1) is black.
        const auto [i0, j0] = placement.lattice_of(0, 0, lattice);
        const auto [i1, j1] = placement.lattice_of(1, 1, lattice);
        const bool even = (std::min(i0, i1) + std::min(j0, j1)) % 2 == 0;
        if (even != (even_black > 0)) continue;
        ++fitting;
        const double downness = along_rows.normalized().y();
        if (!chosen || downness > chosen_downness) {
          chosen = placement;
          chosen_downness = downness;
        }
      }
    }
  }
  if (!chosen) return std::nullopt;
  OrientedCorners result;
  result.ambiguous = fitting > 1;
  result.corners_px.reserve(grid.corner_count());
  for (int row = 0; row < grid.rows; ++row) {
    for (int col = 0; col < grid.cols; ++col)
      result.corners_px.push_back(chosen->px(col, row, lattice));
  }
  return result;
}

}  // namespace waymark::internal
