#include "scoring.h"

#include <algorithm>
#include <limits>
#include <utility>

namespace waymark::bench {
namespace {

// A symmetry of the grid as a map from the detection's (col, row) to the truth's. A transpose is
// only a symmetry of square grids.
struct Symmetry {
  bool transpose;
  bool flip_cols;
  bool flip_rows;
};

int truth_index(const CheckerboardGrid& grid, const Symmetry& s, int col, int row) {
  int c = s.transpose ? row : col;
  int r = s.transpose ? col : row;
  if (s.flip_cols) c = grid.cols - 1 - c;
  if (s.flip_rows) r = grid.rows - 1 - r;
  return r * grid.cols + c;
}

}  // namespace

Score score_detection(const CheckerboardGrid& grid, const std::vector<Eigen::Vector2d>& detected,
                      const std::vector<Eigen::Vector2d>& truth_px, double tolerance_px) {
  Score best;
  const int n = grid.corner_count();
  if (static_cast<int>(detected.size()) != n || static_cast<int>(truth_px.size()) != n) {
    return best;
  }
  double best_max_error = std::numeric_limits<double>::infinity();
  for (int t = 0; t < (grid.cols == grid.rows ? 2 : 1); ++t) {
    for (int fc = 0; fc < 2; ++fc) {
      for (int fr = 0; fr < 2; ++fr) {
        const Symmetry symmetry{t == 1, fc == 1, fr == 1};
        Score score;
        score.errors_px.assign(n, 0.0);
        double max_error = 0;
        for (int row = 0; row < grid.rows; ++row) {
          for (int col = 0; col < grid.cols; ++col) {
            const int ti = truth_index(grid, symmetry, col, row);
            const Eigen::Vector2d offset = detected[row * grid.cols + col] - truth_px[ti];
            score.errors_px[ti] = offset.norm();
            score.mean_offset_px += offset / n;
            max_error = std::max(max_error, score.errors_px[ti]);
          }
        }
        if (max_error < best_max_error) {
          best_max_error = max_error;
          score.correct = max_error <= tolerance_px;
          score.printed_order =
              score.correct && !symmetry.transpose && !symmetry.flip_cols && !symmetry.flip_rows;
          best = std::move(score);
        }
      }
    }
  }
  return best;
}

}  // namespace waymark::bench
