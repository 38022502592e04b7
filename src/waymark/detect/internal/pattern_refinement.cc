#include <waymark/detect/internal/pattern_refinement.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <waymark/core/statistics.h>

namespace waymark::internal {
namespace {

// Pixels used: those with cells of both colours within this many px (each way, in grid
// directions). A sharp edge seen through a pixel and a moderate blur are mostly spent within it;
// further pixels only hold the levels, which the pixels on either side of each edge already give.
constexpr double kEdgeReachPx = 1.0;
// Markers of this printed side (px) and more are fitted on at most every other pixel: half of them
// give most of the accuracy (corner RMSE at 14-20 px, noise sigma 1.5 grey: 0.014 -> 0.017 px) at
// half the cost. Below, too few pixels remain for some markers (the detector's corner RMSE at
// 10-12 px: 0.020 px, 0.046 subsampled from 11 px on, 0.048 subsampled throughout).
constexpr double kSubsampleFromSidePx = 12;
// Above that, a regular lattice of the pixels keeps about this many: the fit's cost then no longer
// grows with the marker's area, and a few hundred pixels spread over every edge still pin the grid
// down better than the border's sides alone.
constexpr double kPixelBudget = 240;
// The fit reaches this far (cells) into the outermost known cells (the quiet ring, or the grid's
// outer ring where no quiet ring is known): beyond, the unknown background would leak in.
constexpr double kDomainInsetCells = 0.5;
// Blur sigma (px): the range it may take, and the round values the start is chosen from (by the
// residual at the start geometry, on one in kStartSearchPixelStep of the fitted pixels; a sharp
// lens plus the pixel's area, whose variance is 1/12 px^2, gives 0.4). From a sigma far too small
// the geometry's steps stop while the blur still moves, and the grid settles where its edges fit
// the wrong blur (bench/markers blur_gaussian_1.5, 40-80 px: corner RMSE 0.030 px from 0.4, 0.023
// from the chosen start).
constexpr double kMinSigmaPx = 0.15;
constexpr double kMaxSigmaPx = 2.5;
constexpr std::array<double, 4> kStartSigmasPx = {0.4, 0.8, 1.3, 1.9};
constexpr std::size_t kStartSearchPixelStep = 8;
// Markers smaller than this (px) start at 0.4 px without the search, which costs about as much as a
// step: on their cells (under 2.5 px) the fit from there lands as well (bench/markers 10-20 px: the
// same corner RMSE).
constexpr double kBlurSearchFromSidePx = 20;
// Model evaluations after the first (each about 1 us per 40 pixels), and Levenberg-Marquardt
// damping. From the edge-refined start a fit converges after 1..3 evaluated steps (most often 1,
// then a small step taken unevaluated, see kConvergedPx).
constexpr int kMaxEvaluations = 4;
constexpr double kStartDamping = 1e-3;
constexpr double kMaxDamping = 1e4;
// Converged once an accepted step moves no printed-square corner by more than this, px; a step
// predicted to move less, from a point that already lowered the cost, is taken without evaluating
// the model there. 0.02: about 10 % more evaluations for 0.001..0.002 px less corner RMSE.
constexpr double kConvergedPx = 0.05;
// Huber weights beyond this many robust sigmas of the start's residuals, and at least this many
// grey levels (a clean render's residuals are mostly the model's own small mismatch).
constexpr double kHuberSigmas = 2.5;
constexpr double kMinHuberGrey = 3.0;
// The fitted model must explain the pixels to this fraction of the marker's contrast (root mean
// square): a pattern that fits worse is not what the image shows there.
constexpr double kMaxRelativeRms = 0.2;
// And to this many times the image's noise plus this fraction of the contrast: a residual far
// above the noise is the model's own mismatch, and where the model is wrong the grid it fits is
// pulled. Motion blur is one (a box along the motion, which a Gaussian of the same variance fits
// with a residual of 5-8 % of the contrast: bench/markers blur_motion_5, corner RMSE 0.022 px
// from the side lines, 0.08 fitted), a specular highlight over the marker another; noise, JPEG
// and low contrast are not, and their markers are fitted (bench/markers varied: corner RMSE 0.114
// px fitted under 20 px only, 0.068 fitted up to 60 px).
constexpr double kMaxNoiseRms = 3.0;
constexpr double kModelRelativeRms = 0.02;
// The largest root mean square residual a fit is kept with (refine_pattern()): one that explains
// the pixels to the noise, or to `confirming_fraction` of the contrast where a reading asks for
// confirmation only (pattern_refinement.h).
struct Acceptance {
  double noise_grey = 0;
  double confirming_fraction = 0;
  bool may_give_up = true;  // see kGiveUpFromSidePx
  double explaining_rms(double contrast) const {
    return std::min(kMaxRelativeRms * contrast,
                    kMaxNoiseRms * noise_grey + kModelRelativeRms * contrast);
  }
  double max_rms(double contrast) const {
    return std::max(explaining_rms(contrast), confirming_fraction * contrast);
  }
};
// A fit whose residual is still more than kGiveUpLimitFactor times that after its first step does
// not get under it in the steps left, and is given up there: on bench/markers at 640x480 every
// fit kept was under 0.75 of its limit after one step, every fit refused still above 1.17
// (ViSP's renders and photo, soft ChArUco prints: a model mismatch of about 3 % of the contrast
// on noise-free pixels). Markers smaller than kGiveUpFromSidePx are fitted to the end: their fit
// is cheap, and the smallest are reported only once fitted (the detector's tiny cells), where a
// slow fit is worth its steps (bench/markers side_10_14: one marker of 80 lost when given up).
constexpr int kStepsToReachLimit = 1;
constexpr double kGiveUpLimitFactor = 1.3;
constexpr double kGiveUpFromSidePx = 20;
// Before the first step is evaluated, the linearised model predicts the residual after it. It is
// no bound (on bench/markers the prediction was 0.35 to 3.6 times the residual then measured), but
// every fit kept was predicted below 1.37 times its limit, and 333 of the 375 given up above 1.6,
// among them most of ViSP's renders and photo: those are given up without the step's shading.
constexpr double kGiveUpPredictedLimitFactor = 1.6;

// Fewer pixels than this cannot pin the 11 parameters and the planes down.
constexpr std::size_t kMinPixels = 40;

// Gauss-Newton parameters: 8 of the homography update, the blur's variance, and the dark and
// contrast levels at the marker's centre. The light planes are solved linearly at each step (exact
// for the given geometry); the two levels stay in the normal equations all the same, because blur
// and contrast trade off on small cells and a step that ignored it would converge slowly. The
// planes' slopes, weakly coupled to the geometry, are left out (half the cost of all 15).
constexpr int kParams = 11;
using Vector = Eigen::Matrix<double, kParams, 1>;
using Matrix = Eigen::Matrix<double, kParams, kParams>;

// The standard normal CDF and density, tabulated on [-kTableReach, kTableReach] and interpolated
// linearly: an erf per grid line per pixel would cost more than the rest of the fit.
constexpr double kTableReach = 4.0;
constexpr int kTableSteps = 512;
struct NormalTable {
  std::array<double, kTableSteps + 2> cdf;
  std::array<double, kTableSteps + 2> pdf;
  NormalTable() {
    for (int i = 0; i <= kTableSteps + 1; ++i) {
      const double z = -kTableReach + 2 * kTableReach * i / kTableSteps;
      cdf[static_cast<std::size_t>(i)] = 0.5 * std::erfc(-z / std::sqrt(2.0));
      pdf[static_cast<std::size_t>(i)] = std::exp(-0.5 * z * z) / std::sqrt(2 * M_PI);
    }
  }
  // The CDF alone.
  double cdf_at(double z) const {
    const double t = table_position(z);
    if (t <= 0) return 0;
    if (t >= kTableSteps) return 1;
    return interpolated(cdf, t);
  }
  void at(double z, double& cdf_out, double& pdf_out) const {
    const double t = table_position(z);
    if (t <= 0) {
      cdf_out = 0;
      pdf_out = 0;
      return;
    }
    if (t >= kTableSteps) {
      cdf_out = 1;
      pdf_out = 0;
      return;
    }
    cdf_out = interpolated(cdf, t);
    pdf_out = interpolated(pdf, t);
  }

 private:
  // z's position in the tables, in steps from their first entry.
  static double table_position(double z) {
    return (z + kTableReach) * (kTableSteps / (2 * kTableReach));
  }
  // The table at position t, inside [0, kTableSteps), interpolated linearly.
  static double interpolated(const std::array<double, kTableSteps + 2>& table, double t) {
    const int i = static_cast<int>(t);
    const double f = t - i;
    const std::size_t k = static_cast<std::size_t>(i);
    return table[k] + f * (table[k + 1] - table[k]);
  }
};

const NormalTable& normal_table() {
  static const NormalTable table;
  return table;
}

// Grid lines within kWindowSigmas of a coordinate are summed (the tails beyond hold 0.1 % of the
// blur), at most kMaxLines of them; a blur wider than kMaxBlurCells cells leaves too little of the
// pattern to fit and is refused.
constexpr double kWindowSigmas = 3.0;
constexpr int kMaxLines = 24;
constexpr double kMaxBlurCells = 2.5;

// floor() for the range of grid coordinates, without a library call.
int floor_int(double x) {
  const int i = static_cast<int>(x);
  return x < i ? i - 1 : i;
}

// The blurred indicator of every cell along one axis at coordinate u (cells), blur s (cells):
// cell i covers [i, i+1], weight(i) = Phi((u - i) / s) - Phi((u - i - 1) / s), with its
// derivatives in u and in the blur sigma (s = sigma * cells_per_px).
struct AxisWeights {
  int first = 0;  // the first cell
  int count = 0;  // cells first .. first + count - 1; all others weigh ~0
  std::array<double, kMaxLines> weight;
  std::array<double, kMaxLines> d_u;
  std::array<double, kMaxLines> d_sigma;

  // Without kDerivatives only the weights (d_u and d_sigma are left as they were).
  template <bool kDerivatives>
  void compute(double u, double s, double inv_sigma) {
    const NormalTable& table = normal_table();
    const double inv_s = 1 / s;
    const double reach = kWindowSigmas * s;
    const int lo = floor_int(u - reach);
    const int hi = std::min(lo + kMaxLines, floor_int(u + reach) + 1);
    first = lo;
    count = hi - lo;
    double z_prev = (u - lo) * inv_s;
    if constexpr (!kDerivatives) {
      double cdf_prev = table.cdf_at(z_prev);
      for (int i = 0; i < count; ++i) {
        z_prev -= inv_s;
        const double cdf = table.cdf_at(z_prev);
        weight[static_cast<std::size_t>(i)] = cdf_prev - cdf;
        cdf_prev = cdf;
      }
      return;
    }
    double cdf_prev = 0;
    double pdf_prev = 0;
    table.at(z_prev, cdf_prev, pdf_prev);
    for (int i = 0; i < count; ++i) {
      const double z = z_prev - inv_s;
      double cdf = 0;
      double pdf = 0;
      table.at(z, cdf, pdf);
      const std::size_t k = static_cast<std::size_t>(i);
      weight[k] = cdf_prev - cdf;
      d_u[k] = (pdf_prev - pdf) * inv_s;
      d_sigma[k] = (pdf * z - pdf_prev * z_prev) * inv_sigma;
      cdf_prev = cdf;
      pdf_prev = pdf;
      z_prev = z;
    }
  }
};

struct Pixel {
  double x = 0;
  double y = 0;
  double grey = 0;
  double lx = 0;  // position relative to the marker's centre, in marker sides (for the planes)
  double ly = 0;
};

// The known pattern: cells [lo, hi)^2 in grid coordinates, 1 = white, padded all round with the
// nearest known cell's colour (cells beyond the known ones only enter through the far tails of the
// blur), so that the blur windows need no bounds checks.
class Pattern {
 public:
  Pattern(const MarkerFamily& family, std::uint64_t sampled_code) {
    const int cells = family.grid_cells();
    // is_white() decodes the code's bit order on every call: once per cell.
    std::vector<double> grid_white(static_cast<std::size_t>(cells * cells));
    for (int y = 0; y < cells; ++y) {
      for (int x = 0; x < cells; ++x) {
        grid_white[static_cast<std::size_t>(y * cells + x)] =
            family.is_white(sampled_code, MarkerCell{x, y}) ? 1 : 0;
      }
    }
    auto grid_at = [&](int x, int y) {
      return grid_white[static_cast<std::size_t>(y * cells + x)];
    };
    bool outer_ring_black = true;
    for (int i = 0; i < cells; ++i) {
      if (grid_at(i, 0) + grid_at(i, cells - 1) + grid_at(0, i) + grid_at(cells - 1, i) > 0) {
        outer_ring_black = false;
      }
    }
    // The quiet ring is known white only around a black outer ring (the decoder's rule too).
    lo_ = outer_ring_black ? -1 : 0;
    hi_ = outer_ring_black ? cells + 1 : cells;
    const int known = hi_ - lo_;
    std::vector<double> known_white(static_cast<std::size_t>(known * known));
    for (int y = lo_; y < hi_; ++y) {
      for (int x = lo_; x < hi_; ++x) {
        const bool inside = x >= 0 && y >= 0 && x < cells && y < cells;
        known_white[static_cast<std::size_t>((y - lo_) * known + (x - lo_))] =
            inside ? grid_at(x, y) : 1;
      }
    }
    stride_ = known + 2 * kPad;
    white_.resize(static_cast<std::size_t>(stride_ * stride_));
    for (int y = lo_ - kPad; y < hi_ + kPad; ++y) {
      // The nearest known row, its ends repeated into the padding.
      const auto known_row = known_white.begin() + static_cast<std::ptrdiff_t>(
                                                       (std::clamp(y, lo_, hi_ - 1) - lo_) * known);
      const auto row = white_.begin() + static_cast<std::ptrdiff_t>(index(lo_ - kPad, y));
      std::fill(row, row + kPad, known_row[0]);
      std::copy(known_row, known_row + known, row + kPad);
      std::fill(row + kPad + known, row + stride_, known_row[known - 1]);
    }
    for (int y = lo_; y < hi_; ++y) {
      for (int x = lo_; x < hi_; ++x) {
        if (x + 1 < hi_ && white(x, y) != white(x + 1, y)) ++edge_cells_;
        if (y + 1 < hi_ && white(x, y) != white(x, y + 1)) ++edge_cells_;
      }
    }
  }
  int lo() const { return lo_; }
  int hi() const { return hi_; }
  // The length of the edges between known cells of two colours, in cell sides.
  int edge_cells() const { return edge_cells_; }
  // Cells within kPad of the known ones only.
  double white(int x, int y) const { return white_[index(x, y)]; }
  // Row y from cell x on: white(x + i, y) = row(x, y)[i].
  const double* row(int x, int y) const { return &white_[index(x, y)]; }

  // The blur windows reach at most kWindowSigmas * kMaxBlurCells + 1 cells beyond the fitted
  // pixels, which lie inside the known cells.
  static constexpr int kPad = 12;

 private:
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>((y - lo_ + kPad) * stride_ + (x - lo_ + kPad));
  }
  int lo_ = 0;
  int hi_ = 0;
  int stride_ = 0;
  std::vector<double> white_;
  int edge_cells_ = 0;
};

// The model's geometric part at one pixel: the blurred coverage, its derivatives in the grid
// coordinates and the blur sigma, and the normalised grid position the homography update uses.
struct Shade {
  double coverage = 0;
  double d_ux = 0;
  double d_uy = 0;
  double d_sigma = 0;
  double vx = 0;
  double vy = 0;
};

using Light = Eigen::Matrix<double, 6, 1>;  // dark = l0 + l1 lx + l2 ly, contrast = l3 + ...

// The parameters: 0..7 the update v -> (M v + t) / (g . v + 1) of v = (u - centre) / centre (u
// the grid coordinates, so the update is well scaled for any grid), 8 the blur's variance (px^2),
// 9 and 10 the dark and contrast levels.
class Fit {
 public:
  Fit(const Pattern& pattern, int cells, std::vector<Pixel> pixels)
      : pattern_(pattern), centre_(0.5 * cells), pixels_(std::move(pixels)) {}

  std::size_t size() const { return pixels_.size(); }
  double huber_grey = 0;  // 0 = plain least squares

  // The geometric part of the model at every pixel; false when the blur spans more than
  // kMaxBlurCells cells somewhere (or the homography folds the pattern). Without kDerivatives
  // only the coverage, for a cost alone: the derivatives are a good half of the work.
  template <bool kDerivatives = true>
  bool shade(const Eigen::Matrix3d& image_to_grid, double sigma_px,
             std::vector<Shade>& shades) const {
    shades.resize(pixels_.size());
    AxisWeights ax;
    AxisWeights ay;
    const double inv_sigma = 1 / sigma_px;
    for (std::size_t n = 0; n < pixels_.size(); ++n) {
      const Pixel& p = pixels_[n];
      const Eigen::Vector3d h = image_to_grid * Eigen::Vector3d(p.x, p.y, 1.0);
      const double w = h.z();
      const double ux = h.x() / w;
      const double uy = h.y() / w;
      // Cells per px across the lines x = const and y = const (the gradients of ux and uy).
      const double ax0 = image_to_grid(0, 0) - ux * image_to_grid(2, 0);
      const double ax1 = image_to_grid(0, 1) - ux * image_to_grid(2, 1);
      const double ay0 = image_to_grid(1, 0) - uy * image_to_grid(2, 0);
      const double ay1 = image_to_grid(1, 1) - uy * image_to_grid(2, 1);
      const double gx = std::sqrt(ax0 * ax0 + ax1 * ax1) / std::abs(w);
      const double gy = std::sqrt(ay0 * ay0 + ay1 * ay1) / std::abs(w);
      const double sx = sigma_px * gx;
      const double sy = sigma_px * gy;
      if (!(sx <= kMaxBlurCells && sy <= kMaxBlurCells && sx > 0 && sy > 0) ||
          !(std::abs(ux - centre_) < 2 * centre_ && std::abs(uy - centre_) < 2 * centre_)) {
        return false;
      }
      ax.compute<kDerivatives>(ux, sx, inv_sigma);
      ay.compute<kDerivatives>(uy, sy, inv_sigma);
      Shade& out = shades[n];
      out = Shade{};
      if constexpr (!kDerivatives) {
        for (int j = 0; j < ay.count; ++j) {
          const double* whites = pattern_.row(ax.first, ay.first + j);
          double s = 0;
          for (int i = 0; i < ax.count; ++i)
            s += whites[i] * ax.weight[static_cast<std::size_t>(i)];
          out.coverage += ay.weight[static_cast<std::size_t>(j)] * s;
        }
        continue;
      }
      for (int j = 0; j < ay.count; ++j) {
        const double* whites = pattern_.row(ax.first, ay.first + j);
        double s = 0;
        double s_du = 0;
        double s_ds = 0;
        for (int i = 0; i < ax.count; ++i) {
          const double white = whites[i];
          const std::size_t ii = static_cast<std::size_t>(i);
          s += white * ax.weight[ii];
          s_du += white * ax.d_u[ii];
          s_ds += white * ax.d_sigma[ii];
        }
        const std::size_t jj = static_cast<std::size_t>(j);
        out.coverage += ay.weight[jj] * s;
        out.d_ux += ay.weight[jj] * s_du;
        out.d_uy += ay.d_u[jj] * s;
        out.d_sigma += ay.weight[jj] * s_ds + ay.d_sigma[jj] * s;
      }
      out.vx = (ux - centre_) / centre_;
      out.vy = (uy - centre_) / centre_;
    }
    return true;
  }

  // The planes by linear least squares for the given shading; false when degenerate.
  bool solve_light(const std::vector<Shade>& shades, Light& light) const {
    // Moments of (1, lx, ly) with themselves weighted by 1, c and c^2, and of the grey.
    Eigen::Matrix3d m0 = Eigen::Matrix3d::Zero();
    Eigen::Matrix3d m1 = Eigen::Matrix3d::Zero();
    Eigen::Matrix3d m2 = Eigen::Matrix3d::Zero();
    Eigen::Vector3d g0 = Eigen::Vector3d::Zero();
    Eigen::Vector3d g1 = Eigen::Vector3d::Zero();
    for (std::size_t n = 0; n < pixels_.size(); ++n) {
      const Pixel& p = pixels_[n];
      const double c = shades[n].coverage;
      const Eigen::Vector3d basis(1.0, p.lx, p.ly);
      const Eigen::Matrix3d outer = basis * basis.transpose();
      m0 += outer;
      m1 += c * outer;
      m2 += (c * c) * outer;
      g0 += p.grey * basis;
      g1 += (p.grey * c) * basis;
    }
    Eigen::Matrix<double, 6, 6> a;
    a << m0, m1, m1, m2;
    Light b;
    b << g0, g1;
    const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(a);
    if (ldlt.info() != Eigen::Success) return false;
    light = ldlt.solve(b);
    return light.allFinite();
  }

  double residual(std::size_t n, const Shade& shade, const Light& l) const {
    const Pixel& p = pixels_[n];
    const double dark = l(0) + l(1) * p.lx + l(2) * p.ly;
    const double contrast = l(3) + l(4) * p.lx + l(5) * p.ly;
    return p.grey - (dark + contrast * shade.coverage);
  }

  // The Huber cost; `squared_sum` the plain sum of squared residuals.
  double cost(const std::vector<Shade>& shades, const Light& light, double& squared_sum) const {
    double cost = 0;
    squared_sum = 0;
    for (std::size_t n = 0; n < pixels_.size(); ++n) {
      const double r = residual(n, shades[n], light);
      const double ar = std::abs(r);
      squared_sum += r * r;
      cost +=
          huber_grey <= 0 || ar <= huber_grey ? 0.5 * r * r : huber_grey * (ar - 0.5 * huber_grey);
    }
    return cost;
  }

  // |residual| of every pixel.
  std::vector<double> abs_residuals(const std::vector<Shade>& shades, const Light& light) const {
    std::vector<double> out(pixels_.size());
    for (std::size_t n = 0; n < pixels_.size(); ++n)
      out[n] = std::abs(residual(n, shades[n], light));
    return out;
  }

  // The Huber-weighted Gauss-Newton normal equations J^T W J, J^T W r of the parameters at the
  // planes `l`.
  void normal_equations(const std::vector<Shade>& shades, double sigma_px, const Light& l,
                        Matrix& normal, Vector& gradient) {
    // The blur's parameter is its variance: blurring is linear in it to first order (the heat
    // equation), where a step in sigma overshoots or stalls.
    const double half_inv_sigma = 0.5 / sigma_px;
    // The rows scaled by the square roots of their weights, then the sums over whole columns: a
    // rank-one update per pixel would load and store the whole 11 x 11 sum for every pixel.
    // Single precision (twice the lanes) is ample for a Gauss-Newton step of a few hundred pixels
    // whose grey levels hold 8 bits.
    jacobian_.resize(static_cast<Eigen::Index>(pixels_.size()), kParams);
    weighted_residual_.resize(static_cast<Eigen::Index>(pixels_.size()));
    for (std::size_t n = 0; n < pixels_.size(); ++n) {
      const Pixel& p = pixels_[n];
      const Shade& s = shades[n];
      const double r = residual(n, s, l);
      const double ar = std::abs(r);
      const double root_weight =
          huber_grey <= 0 || ar <= huber_grey ? 1.0 : std::sqrt(huber_grey / ar);
      const double contrast = (l(3) + l(4) * p.lx + l(5) * p.ly) * root_weight;
      const double cx = contrast * s.d_ux * centre_;
      const double cy = contrast * s.d_uy * centre_;
      const double cv = cx * s.vx + cy * s.vy;
      const Eigen::Index i = static_cast<Eigen::Index>(n);
      jacobian_.row(i) << static_cast<float>(cx * s.vx), static_cast<float>(cx * s.vy),
          static_cast<float>(cx), static_cast<float>(cy * s.vx), static_cast<float>(cy * s.vy),
          static_cast<float>(cy), static_cast<float>(-cv * s.vx), static_cast<float>(-cv * s.vy),
          static_cast<float>(contrast * s.d_sigma * half_inv_sigma),
          static_cast<float>(root_weight), static_cast<float>(root_weight * s.coverage);
      weighted_residual_(i) = static_cast<float>(root_weight * r);
    }
    // The 66 distinct sums of J^T J as dot products of the columns: a general matrix product
    // computes all 121 and spends more than that packing blocks (-2.2 M instructions per 80
    // fitted 14-20 px markers).
    for (int a = 0; a < kParams; ++a) {
      for (int b = 0; b <= a; ++b) {
        normal(a, b) = normal(b, a) = jacobian_.col(a).dot(jacobian_.col(b));
      }
      gradient(a) = jacobian_.col(a).dot(weighted_residual_);
    }
  }

  // image_to_grid after the update `step` (parameters 0..7).
  Eigen::Matrix3d updated(const Eigen::Matrix3d& image_to_grid, const Vector& step) const {
    Eigen::Matrix3d g;
    g << 1 + step(0), step(1), step(2), step(3), 1 + step(4), step(5), step(6), step(7), 1;
    Eigen::Matrix3d to_v;
    to_v << 1 / centre_, 0, -1, 0, 1 / centre_, -1, 0, 0, 1;
    Eigen::Matrix3d from_v;
    from_v << centre_, 0, centre_, 0, centre_, centre_, 0, 0, 1;
    return from_v * g * to_v * image_to_grid;
  }

 private:
  const Pattern& pattern_;
  double centre_;
  std::vector<Pixel> pixels_;
  // normal_equations()'s buffers, kept between steps.
  Eigen::Matrix<float, Eigen::Dynamic, kParams> jacobian_;
  Eigen::VectorXf weighted_residual_;
};

// The start's blur: of kStartSigmasPx, the one whose plain least-squares residual is smallest at
// the start geometry, on one in kStartSearchPixelStep of the pixels.
double start_blur_sigma_px(const Pattern& pattern, int cells, const std::vector<Pixel>& pixels,
                           const Eigen::Matrix3d& image_to_grid) {
  std::vector<Pixel> sparse;
  for (std::size_t n = 0; n < pixels.size(); n += kStartSearchPixelStep) {
    sparse.push_back(pixels[n]);
  }
  const Fit search(pattern, cells, std::move(sparse));
  std::vector<Shade> shades;
  Light light;
  double best_sigma_px = kStartSigmasPx[0];
  double best = std::numeric_limits<double>::infinity();
  for (const double sigma_px : kStartSigmasPx) {
    double squared_sum = 0;
    if (!search.shade<false>(image_to_grid, sigma_px, shades) ||
        !search.solve_light(shades, light)) {
      continue;
    }
    search.cost(shades, light, squared_sum);
    if (squared_sum < best) {
      best = squared_sum;
      best_sigma_px = sigma_px;
    }
  }
  return best_sigma_px;
}

double max_distance(const std::array<Eigen::Vector2d, 4>& a,
                    const std::array<Eigen::Vector2d, 4>& b) {
  double d = 0;
  for (std::size_t k = 0; k < 4; ++k) d = std::max(d, (a[k] - b[k]).norm());
  return d;
}

// The marker's printed square at the start: its centre and mean side in the image.
struct StartSquare {
  std::array<Eigen::Vector2d, 4> corners;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double side_px = 0;
  double cell_px = 0;
};

StartSquare start_square(const Homography& grid_to_image, int cells) {
  StartSquare square;
  square.corners = grid_to_image.map_square(cells);
  for (const Eigen::Vector2d& c : square.corners) square.centre += 0.25 * c;
  for (std::size_t k = 0; k < 4; ++k) {
    square.side_px += 0.25 * (square.corners[k] - square.corners[(k + 1) % 4]).norm();
  }
  square.cell_px = square.side_px / cells;
  return square;
}

// The pixels fitted: within the known pattern (inset) and near a grid line between two colours,
// on a lattice of them for the larger markers. Empty when the pattern maps off to infinity.
std::vector<Pixel> edge_pixels(const cv::Mat& gray, const Homography& grid_to_image,
                               const Eigen::Matrix3d& image_to_grid, const Pattern& pattern,
                               const StartSquare& square) {
  std::vector<Pixel> pixels;
  const double lo = pattern.lo() + kDomainInsetCells;
  const double hi = pattern.hi() - kDomainInsetCells;
  double min_x = gray.cols;
  double min_y = gray.rows;
  double max_x = -1;
  double max_y = -1;
  for (const Eigen::Vector2d& g : {Eigen::Vector2d(lo, lo), Eigen::Vector2d(hi, lo),
                                   Eigen::Vector2d(hi, hi), Eigen::Vector2d(lo, hi)}) {
    const Eigen::Vector2d p = grid_to_image.map(g);
    if (!p.allFinite()) return {};
    min_x = std::min(min_x, p.x());
    min_y = std::min(min_y, p.y());
    max_x = std::max(max_x, p.x());
    max_y = std::max(max_y, p.y());
  }
  const int x0 = std::max(0, static_cast<int>(std::floor(min_x)));
  const int y0 = std::max(0, static_cast<int>(std::floor(min_y)));
  const int x1 = std::min(gray.cols - 1, static_cast<int>(std::ceil(max_x)));
  const int y1 = std::min(gray.rows - 1, static_cast<int>(std::ceil(max_y)));
  const double reach_cells = kEdgeReachPx / square.cell_px;
  // One pixel in `pixel_step`, those with (x + skew * y) a multiple of it: a lattice whose nearest
  // points are about sqrt(pixel_step) apart every way, with a point in every row and column
  // (every other pixel is a checkerboard's black squares), since neighbouring pixels on an edge
  // see nearly the same part of it. The pixels near an edge are a band 2 * kEdgeReachPx wide along
  // every edge of the pattern. (A lattice that a quarter turn maps onto itself would make the fit
  // turn exactly with the image, but such lattices have 1, 2, 5, 10 .. pixels per point: for the
  // same accuracy on 20-60 px markers they cost 20-40 % more per frame.)
  const double band_pixels = 2 * kEdgeReachPx * pattern.edge_cells() * square.cell_px;
  const int pixel_step = square.side_px < kSubsampleFromSidePx
                             ? 1
                             : std::max(2, static_cast<int>(std::ceil(band_pixels / kPixelBudget)));
  const int skew = static_cast<int>(std::lround(std::sqrt(pixel_step)));
  for (int y = y0; y <= y1; ++y) {
    const std::uint8_t* row = gray.ptr<std::uint8_t>(y);
    const int first_x = x0 + (pixel_step - (x0 + skew * y) % pixel_step) % pixel_step;
    for (int x = first_x; x <= x1; x += pixel_step) {
      const Eigen::Vector3d h = image_to_grid * Eigen::Vector3d(x, y, 1.0);
      const double ux = h.x() / h.z();
      const double uy = h.y() / h.z();
      if (!(ux >= lo && ux <= hi && uy >= lo && uy <= hi)) continue;
      // Used when the cells within reach (a square of half-side reach_cells) are not all of one
      // colour: inside a block of one colour only the levels could be learnt.
      const int cx0 = floor_int(ux - reach_cells);
      const int cx1 = floor_int(ux + reach_cells);
      const int cy0 = floor_int(uy - reach_cells);
      const int cy1 = floor_int(uy + reach_cells);
      double whites = 0;
      for (int cy = cy0; cy <= cy1; ++cy) {
        for (int cx = cx0; cx <= cx1; ++cx) whites += pattern.white(cx, cy);
      }
      if (whites == 0 || whites == (cx1 - cx0 + 1) * (cy1 - cy0 + 1)) continue;
      pixels.push_back(Pixel{static_cast<double>(x), static_cast<double>(y),
                             static_cast<double>(row[x]), (x - square.centre.x()) / square.side_px,
                             (y - square.centre.y()) / square.side_px});
    }
  }
  return pixels;
}

// A point of the fit: a geometry and blur, the shading, the planes it implies and the cost there
// (the normal equations only where a step is taken from).
struct Pass {
  Eigen::Matrix3d image_to_grid;
  std::array<Eigen::Vector2d, 4> corners;  // the printed square's, in the image
  double sigma_px = 0;
  std::vector<Shade> shades;
  Light light;
  double cost = 0;
  double squared_sum = 0;
  Matrix normal;
  Vector gradient;
};

// Levenberg-Marquardt from the start's geometry and blur until a step moves no corner by more
// than kConvergedPx; the converged pass, or nullopt when the fit does not converge or does not
// lower the start's cost. `start_rms` gets the start's root mean square residual.
std::optional<Pass> minimise(Fit& fit, int cells, const Eigen::Matrix3d& start_image_to_grid,
                             double start_sigma_px, const Acceptance& acceptance,
                             double& start_rms) {
  // `derivatives`: whether a step will be taken from the pass (linearise), which needs them.
  auto run = [&fit](Pass& pass, bool derivatives) {
    const bool shaded = derivatives
                            ? fit.shade<true>(pass.image_to_grid, pass.sigma_px, pass.shades)
                            : fit.shade<false>(pass.image_to_grid, pass.sigma_px, pass.shades);
    if (!shaded || !fit.solve_light(pass.shades, pass.light) || std::abs(pass.light(3)) < 1) {
      return false;
    }
    if (fit.huber_grey == 0) {
      // The Huber scale, once, from the residuals at the start.
      const double median_residual = upper_median(fit.abs_residuals(pass.shades, pass.light));
      fit.huber_grey = std::max(kMinHuberGrey, kHuberSigmas * 1.4826 * median_residual);
    }
    pass.cost = fit.cost(pass.shades, pass.light, pass.squared_sum);
    return true;
  };
  auto linearise = [&fit](Pass& pass) {
    fit.normal_equations(pass.shades, pass.sigma_px, pass.light, pass.normal, pass.gradient);
  };
  auto corners_of = [cells](const Eigen::Matrix3d& image_to_grid) {
    return Homography(image_to_grid.inverse()).map_square(cells);
  };
  Pass current;
  current.image_to_grid = start_image_to_grid;
  current.corners = corners_of(start_image_to_grid);
  current.sigma_px = start_sigma_px;
  if (!run(current, true)) return std::nullopt;
  linearise(current);
  const double start_cost = current.cost;
  start_rms = std::sqrt(current.squared_sum / fit.size());

  double damping = kStartDamping;
  auto damped_step = [&]() -> std::optional<Vector> {
    Matrix a = current.normal;
    a.diagonal() *= 1 + damping;
    const Eigen::LDLT<Matrix> ldlt(a);
    if (ldlt.info() != Eigen::Success) return std::nullopt;
    const Vector step = ldlt.solve(current.gradient);
    if (!step.allFinite()) return std::nullopt;
    return step;
  };
  std::optional<Vector> first_step = damped_step();
  if (!first_step) return std::nullopt;
  if (acceptance.may_give_up) {
    // The weighted sum of squares after the step, of r - J step, from the normal equations.
    const double decrease =
        2 * first_step->dot(current.gradient) - first_step->dot(current.normal * *first_step);
    const double predicted_rms =
        std::sqrt(std::max(0.0, current.squared_sum - decrease) / fit.size());
    if (predicted_rms >
        kGiveUpPredictedLimitFactor * acceptance.max_rms(std::abs(current.light(3)))) {
      return std::nullopt;
    }
  }
  int steps = 0;  // accepted
  bool converged = false;
  bool improved = false;
  Pass trial;
  for (int evaluation = 0; evaluation < kMaxEvaluations && !converged; ++evaluation) {
    const std::optional<Vector> next = evaluation == 0 ? first_step : damped_step();
    if (!next) return std::nullopt;
    const Vector& step = *next;
    trial.image_to_grid = fit.updated(current.image_to_grid, step);
    trial.corners = corners_of(trial.image_to_grid);
    trial.sigma_px = std::sqrt(std::clamp(current.sigma_px * current.sigma_px + step(8),
                                          kMinSigmaPx * kMinSigmaPx, kMaxSigmaPx * kMaxSigmaPx));
    const double moved = max_distance(trial.corners, current.corners);
    if (improved && moved < kConvergedPx) {
      // A step this small from a point that already lowered the cost is taken without being
      // evaluated (the shading would cost as much as a step): the levels and the residual stay
      // those of the point it starts from.
      current.image_to_grid = trial.image_to_grid;
      current.corners = trial.corners;
      current.sigma_px = trial.sigma_px;
      converged = true;
    } else if (run(trial, !(moved < kConvergedPx)) && trial.cost < current.cost) {
      // (A trial moving less than kConvergedPx ends the fit if it is taken: no step from it.)
      std::swap(current, trial);
      damping = std::max(1e-7, 0.3 * damping);
      improved = true;
      ++steps;
      if (acceptance.may_give_up && steps >= kStepsToReachLimit &&
          std::sqrt(current.squared_sum / fit.size()) >
              kGiveUpLimitFactor * acceptance.max_rms(std::abs(current.light(3)))) {
        return std::nullopt;
      }
      converged = moved < kConvergedPx;
      if (!converged) linearise(current);
    } else {
      damping *= 10;
      if (damping > kMaxDamping) break;
    }
  }
  if (!converged || !(current.cost < start_cost)) return std::nullopt;
  return current;
}

}  // namespace

std::optional<PatternFit> refine_pattern(const cv::Mat& gray, const Homography& grid_to_image,
                                         const MarkerFamily& family, std::uint64_t sampled_code,
                                         double max_corner_shift_cells, double noise_grey,
                                         double start_sigma_px, double confirming_rms_fraction) {
  const int cells = family.grid_cells();
  const Pattern pattern(family, sampled_code);
  const Eigen::Matrix3d start_image_to_grid = grid_to_image.matrix().inverse();
  if (!start_image_to_grid.allFinite()) return std::nullopt;
  const StartSquare square = start_square(grid_to_image, cells);
  if (!(square.side_px > 0)) return std::nullopt;
  std::vector<Pixel> pixels =
      edge_pixels(gray, grid_to_image, start_image_to_grid, pattern, square);
  if (pixels.size() < kMinPixels) return std::nullopt;

  if (!(start_sigma_px > 0)) {
    start_sigma_px = square.side_px < kBlurSearchFromSidePx
                         ? kStartSigmasPx[0]
                         : start_blur_sigma_px(pattern, cells, pixels, start_image_to_grid);
  }
  start_sigma_px = std::clamp(start_sigma_px, kMinSigmaPx, kMaxSigmaPx);
  Fit fit(pattern, cells, std::move(pixels));
  const Acceptance acceptance{noise_grey, confirming_rms_fraction,
                              square.side_px >= kGiveUpFromSidePx};
  double rms_before = 0;
  const std::optional<Pass> fitted =
      minimise(fit, cells, start_image_to_grid, start_sigma_px, acceptance, rms_before);
  if (!fitted) return std::nullopt;

  const double contrast = std::abs(fitted->light(3));
  const double rms_after = std::sqrt(fitted->squared_sum / fit.size());
  const bool explains_to_noise = rms_after <= acceptance.explaining_rms(contrast);
  if (!(rms_after <= acceptance.max_rms(contrast))) return std::nullopt;
  if (!(max_distance(fitted->corners, square.corners) <= max_corner_shift_cells * square.cell_px)) {
    return std::nullopt;
  }
  return PatternFit{Homography(fitted->image_to_grid.inverse()), fitted->sigma_px, rms_before,
                    rms_after, explains_to_noise};
}

}  // namespace waymark::internal
