#include <waymark/detect/internal/blurred_cells.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

namespace waymark::internal {
namespace {

// A cell whose best-fitting colour lies this close to 0.5 is uncertain (as kUncertainFraction of
// cell_decoding.cc is for a threshold).
constexpr double kUncertainBlurredFraction = 0.1;
// The model must explain the cells to this fraction of the contrast (rms): a blurred print does,
// to its noise and the sampling's share of the next cells; clutter does not.
constexpr double kMaxResidualFraction = 0.1;
// Leaks tried: a neighbour's share of a cell's grey for a blur (sigma) of about 0.4, 0.55 and 0.8
// cell. Colours are read up to a leak of about 0.18 (sigma 0.6 cell; blurred_cells_test); beyond,
// the centre weight 1 - 2 leak nears a half and the colour updates settle on wrong readings.
// Finer steps, and a leak per grid axis for tilted markers, read no more markers of bench/markers'
// charuco scenes.
constexpr std::array<double, 3> kLeaks = {0.07, 0.14, 0.21};
// Colour updates per fit: each pass sets every read cell to the colour that explains its
// neighbourhood best; they settle in two or three.
constexpr int kMaxPasses = 4;
// Largest grid of a family with a quiet ring (aruco_7x7 has 9 cells plus the ring).
constexpr int kMaxExtended = 16;

using Levels = Eigen::Matrix<double, 6, 1>;  // black plane (1, x, y), then white plane

struct Grid {
  int cells = 0;
  int extended() const { return cells + 2; }
  // Index into the extended grid (quiet ring included) of cell (x, y), x, y in [-1, cells].
  int at(int x, int y) const { return (y + 1) * extended() + (x + 1); }
};

struct Fit {
  std::array<double, kMaxExtended * kMaxExtended> colour{};  // extended grid, 0 black .. 1 white
  double leak = 0;
  Levels levels = Levels::Zero();
  // The blurred colour of every grid cell (row-major), kept in step with `colour`.
  std::array<double, kMaxExtended * kMaxExtended> blurred{};
  double sse = std::numeric_limits<double>::infinity();
};

double kernel(double leak, int offset) { return offset == 0 ? 1 - 2 * leak : leak; }

double black_at(const Levels& l, double x, double y) { return l(0) + l(1) * x + l(2) * y; }
double white_at(const Levels& l, double x, double y) { return l(3) + l(4) * x + l(5) * y; }

class BlurModel {
 public:
  BlurModel(const CellGreys& greys, const MarkerFamily& family) : greys_(greys) {
    grid_.cells = greys.cells();
    for (int y = 0; y < grid_.cells; ++y) {
      for (int x = 0; x < grid_.cells; ++x) {
        const MarkerCellKind kind = family.cell_kind({x, y});
        if (kind == MarkerCellKind::kData || kind == MarkerCellKind::kEither)
          read_.push_back({x, y});
      }
    }
  }

  const Grid& grid() const { return grid_; }
  const std::vector<MarkerCell>& read_cells() const { return read_; }

  // Colours, levels and the residual for the leak of `fit`, starting from its colours.
  void settle(Fit& fit) const {
    for (int y = 0; y < grid_.cells; ++y) {
      for (int x = 0; x < grid_.cells; ++x) fit.blurred[blurred_index(x, y)] = blurred(fit, x, y);
    }
    for (int pass = 0; pass < kMaxPasses; ++pass) {
      if (!fit_levels(fit)) return;
      bool changed = false;
      for (const MarkerCell& cell : read_) {
        const bool white = own_colour(fit, cell) > 0.5;
        double& colour = fit.colour[static_cast<std::size_t>(grid_.at(cell.x, cell.y))];
        if ((colour > 0.5) != white) {
          const double change = white ? 1 : -1;
          colour = white ? 1 : 0;
          for_neighbours(fit, cell, [&](int x, int y, double weight) {
            fit.blurred[blurred_index(x, y)] += weight * change;
          });
          changed = true;
        }
      }
      if (!changed) break;
    }
    if (!fit_levels(fit)) fit.sse = std::numeric_limits<double>::infinity();
  }

  // The colour (continuous) that best explains the greys of `cell`'s neighbourhood, the others'
  // colours and the levels held.
  double own_colour(const Fit& fit, MarkerCell cell) const {
    const double own = fit.colour[static_cast<std::size_t>(grid_.at(cell.x, cell.y))];
    double numerator = 0;
    double denominator = 0;
    for_neighbours(fit, cell, [&](int x, int y, double weight) {
      const double cx = x + 0.5;
      const double cy = y + 0.5;
      const double black = black_at(fit.levels, cx, cy);
      const double contrast = white_at(fit.levels, cx, cy) - black;
      const double others = fit.blurred[blurred_index(x, y)] - weight * own;
      const double residual = greys_.at(x, y) - black - contrast * others;
      numerator += weight * contrast * residual;
      denominator += weight * contrast * weight * contrast;
    });
    return denominator > 0 ? numerator / denominator : 0.5;
  }

 private:
  std::size_t blurred_index(int x, int y) const {
    return static_cast<std::size_t>(y * grid_.cells + x);
  }

  // Calls visit(x, y, weight) for every grid cell whose grey `cell`'s colour enters, with its
  // kernel weight.
  template <typename Visit>
  void for_neighbours(const Fit& fit, MarkerCell cell, Visit&& visit) const {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int x = cell.x + dx;
        const int y = cell.y + dy;
        if (x < 0 || y < 0 || x >= grid_.cells || y >= grid_.cells) continue;
        visit(x, y, kernel(fit.leak, dx) * kernel(fit.leak, dy));
      }
    }
  }

  // The blurred colour at cell (x, y) of the grid.
  double blurred(const Fit& fit, int x, int y) const {
    double sum = 0;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        sum += kernel(fit.leak, dx) * kernel(fit.leak, dy) *
               fit.colour[static_cast<std::size_t>(grid_.at(x + dx, y + dy))];
      }
    }
    return sum;
  }

  // Least-squares levels for the colours held, and the residual; false when degenerate.
  bool fit_levels(Fit& fit) const {
    Eigen::Matrix<double, 6, 6> normal = Eigen::Matrix<double, 6, 6>::Zero();
    Levels rhs = Levels::Zero();
    for (int y = 0; y < grid_.cells; ++y) {
      for (int x = 0; x < grid_.cells; ++x) {
        const double p = fit.blurred[blurred_index(x, y)];
        const double cx = x + 0.5;
        const double cy = y + 0.5;
        Levels row;
        row << (1 - p), (1 - p) * cx, (1 - p) * cy, p, p * cx, p * cy;
        normal.selfadjointView<Eigen::Lower>().rankUpdate(row);
        rhs += row * greys_.at(x, y);
      }
    }
    const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(normal.selfadjointView<Eigen::Lower>());
    if (ldlt.info() != Eigen::Success) return false;
    fit.levels = ldlt.solve(rhs);
    if (!fit.levels.allFinite()) return false;
    fit.sse = 0;
    for (int y = 0; y < grid_.cells; ++y) {
      for (int x = 0; x < grid_.cells; ++x) {
        const double cx = x + 0.5;
        const double cy = y + 0.5;
        const double black = black_at(fit.levels, cx, cy);
        const double p = fit.blurred[blurred_index(x, y)];
        const double residual =
            greys_.at(x, y) - black - (white_at(fit.levels, cx, cy) - black) * p;
        fit.sse += residual * residual;
      }
    }
    return true;
  }

  const CellGreys& greys_;
  Grid grid_;
  std::vector<MarkerCell> read_;
};

// The Gaussian sigma (cells) that puts `leak` of a neighbouring cell's colour at a cell's
// centre: leak = Phi(-0.5 / sigma) - Phi(-1.5 / sigma), increasing up to sigma = 1 cell.
double sigma_for_leak_cells(double leak) {
  auto leak_of = [](double sigma) {
    auto phi = [](double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); };
    return phi(-0.5 / sigma) - phi(-1.5 / sigma);
  };
  double low = 0.05;
  double high = 1.0;
  for (int i = 0; i < 30; ++i) {
    const double mid = 0.5 * (low + high);
    (leak_of(mid) < leak ? low : high) = mid;
  }
  return 0.5 * (low + high);
}

bool has_white_quiet_ring(const MarkerFamily& family) {
  const auto references = family.reference_cells();
  return std::any_of(references.begin(), references.end(),
                     [](const ReferenceCell& r) { return r.cell.x < 0 && r.white && !r.either; });
}

}  // namespace

std::optional<BlurredCells> read_blurred_cells(const CellGreys& greys, const MarkerFamily& family,
                                               const std::vector<bool>& start_white) {
  const int cells = greys.cells();
  if (cells + 2 > kMaxExtended || !has_white_quiet_ring(family) ||
      start_white.size() != static_cast<std::size_t>(cells * cells)) {
    return std::nullopt;
  }
  const BlurModel model(greys, family);
  const Grid& grid = model.grid();
  Fit start;
  for (int y = -1; y <= cells; ++y) {
    for (int x = -1; x <= cells; ++x) {
      const bool inside = x >= 0 && y >= 0 && x < cells && y < cells;
      bool white = true;  // the quiet ring
      if (inside) {
        const MarkerCellKind kind = family.cell_kind({x, y});
        white = kind == MarkerCellKind::kWhite ||
                ((kind == MarkerCellKind::kData || kind == MarkerCellKind::kEither) &&
                 start_white[static_cast<std::size_t>(y * cells + x)]);
      }
      start.colour[static_cast<std::size_t>(grid.at(x, y))] = white ? 1 : 0;
    }
  }

  Fit best;
  for (double leak : kLeaks) {
    Fit fit = start;
    fit.leak = leak;
    model.settle(fit);
    if (fit.sse < best.sse) best = fit;
  }
  if (!std::isfinite(best.sse)) return std::nullopt;

  const double centre = 0.5 * cells;
  const double contrast =
      white_at(best.levels, centre, centre) - black_at(best.levels, centre, centre);
  const double rms = std::sqrt(best.sse / (cells * cells));
  if (!(contrast > 0) || rms > kMaxResidualFraction * contrast) return std::nullopt;

  BlurredCells result;
  result.white.assign(static_cast<std::size_t>(cells * cells), false);
  for (int y = 0; y < cells; ++y) {
    for (int x = 0; x < cells; ++x) {
      result.white[static_cast<std::size_t>(y * cells + x)] =
          best.colour[static_cast<std::size_t>(grid.at(x, y))] > 0.5;
    }
  }
  result.levels.black = best.levels.head<3>();
  result.levels.white = best.levels.tail<3>();
  result.leak = best.leak;
  result.blur_sigma_cells = sigma_for_leak_cells(best.leak);
  result.rms_grey = rms;
  double margin = std::numeric_limits<double>::infinity();
  for (const MarkerCell& cell : model.read_cells()) {
    const double distance = std::abs(model.own_colour(best, cell) - 0.5);
    margin = std::min(margin, distance);
    if (distance < kUncertainBlurredFraction) ++result.uncertain;
  }
  result.margin_grey = margin * contrast;
  return result;
}

}  // namespace waymark::internal
