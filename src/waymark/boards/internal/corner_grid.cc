#include <waymark/boards/internal/corner_grid.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <unordered_map>

#include <waymark/boards/internal/point_buckets.h>

namespace waymark::internal {
namespace {

constexpr std::array<std::array<int, 2>, 4> kDirections = {{{1, 0}, {-1, 0}, {0, 1}, {0, -1}}};
constexpr int kSeedNeighbours = 6;
constexpr double kBucketPx = 16;
constexpr int kSlack = 2;  // lattice lines allowed beyond the board while growing

bool opposite_polarity(const SaddleCandidate& a, const SaddleCandidate& b) {
  return a.junction.polarity.dot(b.junction.polarity) < 0;
}

// Grows one lattice from one seed. Nodes live in a dense square of (2E+1)^2 cells centred on
// the seed, E = the longer board side + kSlack: the lattice may grow a little beyond the board
// (an outer row of T-junctions where the white margin meets a dark surround can look like
// corners), and finish() then picks the board-sized window with the most nodes.
class GridGrower {
 public:
  GridGrower(const std::vector<SaddleCandidate>& candidates,
             const std::vector<Eigen::Vector2d>& positions, const PointBuckets& buckets,
             const CheckerboardGrid& grid, const CornerGridOptions& options)
      : candidates_(candidates),
        positions_(positions),
        buckets_(buckets),
        grid_(grid),
        options_(options),
        extent_(std::max(grid.cols, grid.rows) + kSlack),
        side_(2 * extent_ + 1),
        used_in_attempt_(candidates.size(), -1) {}

  // The grid grown from `seed`, or nullopt; `members` receives the candidates it took.
  std::optional<CornerGrid> grow(int seed, std::vector<int>* members) {
    ++attempt_;
    members->clear();
    members_ = members;
    node_.assign(static_cast<std::size_t>(side_) * side_, -1);
    filled_.clear();
    int first = -1, second = -1;
    if (!seed_neighbours(seed, &first, &second)) return std::nullopt;
    i_min_ = i_max_ = j_min_ = j_max_ = 0;
    set_node(0, 0, seed);
    set_node(1, 0, first);
    set_node(0, 1, second);
    std::deque<std::array<int, 2>> queue = {{0, 0}, {1, 0}, {0, 1}};
    while (!queue.empty()) {
      const auto [i, j] = queue.front();
      queue.pop_front();
      for (const auto& [di, dj] : kDirections) {
        const int ti = i + di, tj = j + dj;
        if (!in_range(ti, tj) || node(ti, tj) >= 0) continue;
        Eigen::Vector2d predicted;
        double step_px = 0;
        if (!predict(i, j, di, dj, &predicted, &step_px)) continue;
        const SaddleCandidate& from = candidates_[node(i, j)];
        const int found = buckets_.nearest(predicted, options_.tolerance * step_px, [&](int k) {
          return used_in_attempt_[k] != attempt_ && opposite_polarity(candidates_[k], from);
        });
        if (found < 0) continue;
        if (!fits_board(ti, tj)) continue;
        set_node(ti, tj, found);
        queue.push_back({ti, tj});
        // Neighbours of the new node may now predict into their empty cells.
        for (const auto& [ni, nj] : kDirections) {
          if (in_range(ti + ni, tj + nj) && node(ti + ni, tj + nj) >= 0) {
            queue.push_back({ti + ni, tj + nj});
          }
        }
      }
    }
    return finish();
  }

 private:
  int index(int i, int j) const { return (j + extent_) * side_ + (i + extent_); }
  bool in_range(int i, int j) const {
    return i >= -extent_ && i <= extent_ && j >= -extent_ && j <= extent_;
  }
  int node(int i, int j) const { return in_range(i, j) ? node_[index(i, j)] : -1; }
  bool has(int i, int j) const {
    return in_range(i, j) && (node_[index(i, j)] >= 0 || filled_.count(index(i, j)) > 0);
  }
  Eigen::Vector2d position(int i, int j) const {
    const int n = node(i, j);
    return n >= 0 ? positions_[n] : filled_.at(index(i, j));
  }

  void set_node(int i, int j, int candidate) {
    node_[index(i, j)] = candidate;
    used_in_attempt_[candidate] = attempt_;
    members_->push_back(candidate);
    i_min_ = std::min(i_min_, i);
    i_max_ = std::max(i_max_, i);
    j_min_ = std::min(j_min_, j);
    j_max_ = std::max(j_max_, j);
  }

  // Whether adding node (i, j) keeps the lattice within the board's size plus kSlack lines.
  bool fits_board(int i, int j) const {
    const int w = std::max(i_max_, i) - std::min(i_min_, i) + 1;
    const int h = std::max(j_max_, j) - std::min(j_min_, j) + 1;
    const int small = std::min(grid_.cols, grid_.rows) + kSlack;
    const int large = std::max(grid_.cols, grid_.rows) + kSlack;
    return std::max(w, h) <= large && std::min(w, h) <= small;
  }

  // The two nearest neighbours of opposite polarity that span a non-degenerate parallelogram.
  bool seed_neighbours(int seed, int* first, int* second) const {
    const Eigen::Vector2d& p = positions_[seed];
    std::array<std::pair<double, int>, kSeedNeighbours> nearest;
    int count = 0;
    for (std::size_t k = 0; k < candidates_.size(); ++k) {
      if (static_cast<int>(k) == seed || !opposite_polarity(candidates_[k], candidates_[seed])) {
        continue;
      }
      const double d2 = (positions_[k] - p).squaredNorm();
      if (count == kSeedNeighbours && d2 >= nearest[count - 1].first) continue;
      // Insertion into the short sorted list.
      int slot = count < kSeedNeighbours ? count++ : kSeedNeighbours - 1;
      for (; slot > 0 && nearest[slot - 1].first > d2; --slot) nearest[slot] = nearest[slot - 1];
      nearest[slot] = {d2, static_cast<int>(k)};
    }
    if (count < 2) return false;
    *first = nearest[0].second;
    const Eigen::Vector2d d1 = positions_[*first] - p;
    for (int n = 1; n < count; ++n) {
      const Eigen::Vector2d d2 = positions_[nearest[n].second] - p;
      const double ratio = d2.norm() / d1.norm();
      const double sine = std::abs(d1.x() * d2.y() - d1.y() * d2.x()) / (d1.norm() * d2.norm());
      if (ratio < 4 && sine > 0.5) {
        *second = nearest[n].second;
        return true;
      }
    }
    return false;
  }

  // Where the neighbour of (i, j) in direction (di, dj) should be, and the local step length.
  bool predict(int i, int j, int di, int dj, Eigen::Vector2d* predicted, double* step_px) const {
    const Eigen::Vector2d p = position(i, j);
    if (has(i - di, j - dj)) {
      const Eigen::Vector2d step = p - position(i - di, j - dj);
      *predicted = p + step;
      *step_px = step.norm();
      return true;
    }
    for (const int side : {1, -1}) {
      const int pi = side * dj, pj = side * di;  // perpendicular offset
      if (has(i + pi, j + pj) && has(i + di + pi, j + dj + pj)) {
        const Eigen::Vector2d step = position(i + di + pi, j + dj + pj) - position(i + pi, j + pj);
        *predicted = p + step;
        *step_px = step.norm();
        return true;
      }
    }
    return false;
  }

  // Picks the board-sized window with the most nodes, fills its allowed holes by prediction
  // and returns it. Whether the lattice is in truth a larger board is decided by the square
  // colours beyond it (board_orientation.h), not here.
  std::optional<CornerGrid> finish() {
    int best_count = -1, best_i = 0, best_j = 0, best_w = 0, best_h = 0;
    for (const bool turned : {false, true}) {
      const int w = turned ? grid_.rows : grid_.cols, h = turned ? grid_.cols : grid_.rows;
      for (int j0 = j_min_; j0 + h - 1 <= j_max_; ++j0) {
        for (int i0 = i_min_; i0 + w - 1 <= i_max_; ++i0) {
          int count = 0;
          for (int j = j0; j < j0 + h; ++j) {
            for (int i = i0; i < i0 + w; ++i) count += node(i, j) >= 0;
          }
          if (count > best_count) {
            best_count = count;
            best_i = i0, best_j = j0, best_w = w, best_h = h;
          }
        }
      }
    }
    int missing = best_w * best_h - best_count;
    if (best_count < 0 || missing > options_.max_missing_corners) return std::nullopt;
    // Only the window's own nodes take part from here on.
    for (int j = j_min_; j <= j_max_; ++j) {
      for (int i = i_min_; i <= i_max_; ++i) {
        if (i < best_i || i >= best_i + best_w || j < best_j || j >= best_j + best_h) {
          node_[index(i, j)] = -1;
        }
      }
    }
    i_min_ = best_i, i_max_ = best_i + best_w - 1, j_min_ = best_j, j_max_ = best_j + best_h - 1;
    // Each pass fills the holes that have a predicting neighbour; new fills help the next pass.
    for (bool progress = true; missing > 0 && progress;) {
      progress = false;
      for (int j = j_min_; j <= j_max_; ++j) {
        for (int i = i_min_; i <= i_max_; ++i) {
          if (has(i, j)) continue;
          for (const auto& [di, dj] : kDirections) {
            Eigen::Vector2d predicted;
            double step_px = 0;
            if (has(i - di, j - dj) && predict(i - di, j - dj, di, dj, &predicted, &step_px)) {
              filled_[index(i, j)] = predicted;
              --missing;
              progress = true;
              break;
            }
          }
        }
      }
    }
    if (missing > 0) return std::nullopt;
    CornerGrid result;
    result.width = best_w;
    result.height = best_h;
    for (int j = j_min_; j <= j_max_; ++j) {
      for (int i = i_min_; i <= i_max_; ++i) {
        result.positions_px.push_back(position(i, j));
        result.predicted.push_back(node(i, j) < 0);
      }
    }
    return result;
  }

  const std::vector<SaddleCandidate>& candidates_;
  const std::vector<Eigen::Vector2d>& positions_;
  const PointBuckets& buckets_;
  const CheckerboardGrid& grid_;
  const CornerGridOptions& options_;
  const int extent_;
  const int side_;
  std::vector<int> node_;
  std::unordered_map<int, Eigen::Vector2d> filled_;  // cell index -> predicted position
  std::vector<int> used_in_attempt_;
  std::vector<int>* members_ = nullptr;
  int attempt_ = 0;
  int i_min_ = 0, i_max_ = 0, j_min_ = 0, j_max_ = 0;
};

}  // namespace

std::optional<CornerGrid> find_corner_grid(const std::vector<SaddleCandidate>& candidates,
                                           int image_width, int image_height,
                                           const CheckerboardGrid& grid,
                                           const CornerGridOptions& options) {
  const int needed = grid.corner_count() - options.max_missing_corners;
  if (static_cast<int>(candidates.size()) < std::max(3, needed)) return std::nullopt;
  std::vector<Eigen::Vector2d> positions;
  positions.reserve(candidates.size());
  for (const SaddleCandidate& c : candidates) positions.push_back(c.position_px);
  const PointBuckets buckets(positions, kBucketPx, image_width, image_height);
  GridGrower grower(candidates, positions, buckets, grid, options);

  // A failed lattice's members would grow the same lattice again, so they seed no more.
  std::vector<bool> consumed(candidates.size(), false);
  std::vector<int> members;
  int seeds = 0;
  for (std::size_t seed = 0; seed < candidates.size() && seeds < options.max_seeds; ++seed) {
    if (consumed[seed]) continue;
    ++seeds;
    if (auto result = grower.grow(static_cast<int>(seed), &members)) return result;
    consumed[seed] = true;
    for (const int m : members) consumed[m] = true;
  }
  return std::nullopt;
}

}  // namespace waymark::internal
