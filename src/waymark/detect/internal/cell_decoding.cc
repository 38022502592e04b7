#include <waymark/detect/internal/cell_decoding.h>

#include <cmath>
#include <limits>

#include <Eigen/Cholesky>

namespace waymark::internal {
namespace {

// A data cell closer to the threshold than this fraction of the black-to-white step is uncertain.
constexpr double kUncertainFraction = 0.1;
// So is a data cell whose samples spread over more than this fraction of the step.
constexpr double kMaxSpreadFraction = 0.6;

// grey = c0 + c1 x + c2 y over the cells given, or a constant when they are too few to fit a
// plane (then c1 = c2 = 0). Returns false when no cell is given.
bool fit_plane(const std::vector<Eigen::Vector3d>& samples, Eigen::Vector3d& plane) {
  if (samples.empty()) return false;
  if (samples.size() < 6) {
    double sum = 0;
    for (const Eigen::Vector3d& s : samples) sum += s.z();
    plane = Eigen::Vector3d(sum / static_cast<double>(samples.size()), 0, 0);
    return true;
  }
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& s : samples) {
    const Eigen::Vector3d row(1, s.x(), s.y());
    normal += row * row.transpose();
    rhs += row * s.z();
  }
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(normal);
  if (ldlt.info() != Eigen::Success) return false;
  plane = ldlt.solve(rhs);
  return plane.allFinite();
}

double eval(const Eigen::Vector3d& plane, double x, double y) {
  return plane(0) + plane(1) * x + plane(2) * y;
}

}  // namespace

FamilyDecoder::FamilyDecoder(const MarkerFamily& family, int max_bit_errors)
    : lookup_(family, max_bit_errors) {
  const int cells = family.grid_cells();
  bool outer_ring_black = true;
  for (int y = 0; y < cells; ++y) {
    for (int x = 0; x < cells; ++x) {
      const MarkerCellKind kind = family.cell_kind(MarkerCell{x, y});
      const bool on_ring = x == 0 || y == 0 || x == cells - 1 || y == cells - 1;
      if (on_ring && kind != MarkerCellKind::kBlack) outer_ring_black = false;
      if (kind != MarkerCellKind::kData) {
        references_.push_back(Reference{x, y, kind == MarkerCellKind::kWhite});
      }
    }
  }
  // Where the printed square ends in a black ring, the quiet zone around it must be light: that
  // is what tells a marker from a dark patch of texture.
  if (outer_ring_black) {
    for (int i = -1; i <= cells; ++i) {
      references_.push_back(Reference{i, -1, true});
      references_.push_back(Reference{i, cells, true});
      if (i >= 0 && i < cells) {
        references_.push_back(Reference{-1, i, true});
        references_.push_back(Reference{cells, i, true});
      }
    }
  }
}

std::optional<DecodedCells> FamilyDecoder::decode(const CellGreys& greys,
                                                  const DecodeLimits& limits) const {
  const MarkerFamily& fam = family();
  Eigen::Vector3d black;
  Eigen::Vector3d white;
  std::vector<bool> use(references_.size(), true);
  int disagreeing = 0;
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<Eigen::Vector3d> black_samples;
    std::vector<Eigen::Vector3d> white_samples;
    for (std::size_t i = 0; i < references_.size(); ++i) {
      if (!use[i]) continue;
      const Reference& r = references_[i];
      (r.white ? white_samples : black_samples)
          .emplace_back(r.x + 0.5, r.y + 0.5, greys.at(r.x, r.y));
    }
    if (!fit_plane(black_samples, black) || !fit_plane(white_samples, white)) return std::nullopt;
    disagreeing = 0;
    for (std::size_t i = 0; i < references_.size(); ++i) {
      const Reference& r = references_[i];
      const double cx = r.x + 0.5;
      const double cy = r.y + 0.5;
      const double threshold = 0.5 * (eval(black, cx, cy) + eval(white, cx, cy));
      const bool looks_white = greys.at(r.x, r.y) > threshold;
      use[i] = looks_white == r.white;
      if (!use[i]) ++disagreeing;
    }
    if (disagreeing == 0) break;
  }
  if (disagreeing > limits.max_reference_error_fraction * static_cast<double>(references_.size())) {
    return std::nullopt;
  }
  const double centre = 0.5 * fam.grid_cells();
  if (eval(white, centre, centre) - eval(black, centre, centre) < limits.min_contrast_grey) {
    return std::nullopt;
  }

  double margin = std::numeric_limits<double>::infinity();
  int uncertain = 0;
  const std::uint64_t code = fam.read_code([&](const MarkerCell& cell) {
    const double cx = cell.x + 0.5;
    const double cy = cell.y + 0.5;
    const double b = eval(black, cx, cy);
    const double w = eval(white, cx, cy);
    const double threshold = 0.5 * (b + w);
    const double grey = greys.at(cell.x, cell.y);
    margin = std::min(margin, std::abs(grey - threshold));
    if (std::abs(grey - threshold) < kUncertainFraction * (w - b) ||
        greys.spread(cell.x, cell.y) > kMaxSpreadFraction * (w - b)) {
      ++uncertain;
    }
    return grey > threshold;
  });
  const std::optional<CodeMatch> match = lookup_.find(code);
  if (!match) return std::nullopt;
  // Cells near the threshold are read as erasures: a code of minimum distance d tells its ids
  // apart with t errors and e erasures only while 2 t + e < d. Lettering, grids and other
  // marker-like clutter fall through here, as their "cells" straddle edges.
  if (2 * match->hamming + uncertain >= std::max(1, fam.min_hamming())) return std::nullopt;
  return DecodedCells{*match, margin, GreyLevels{black, white}};
}

}  // namespace waymark::internal
