#include <waymark/boards/internal/corner_refinement.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include <Eigen/Dense>

#include <waymark/core/simd_clones.h>

namespace waymark::internal {

namespace {

// Eight floats (GCC/Clang vector extension; without AVX the compiler splits each into two SSE
// vectors): the window's sums run across eight pixels of a row at a time.
typedef float Vector8 __attribute__((vector_size(32)));
constexpr int kLanes = 8;
constexpr Vector8 kLaneIndex = {0, 1, 2, 3, 4, 5, 6, 7};

float horizontal_sum(const Vector8& v) {
  float sum = 0;
  for (int i = 0; i < kLanes; ++i) sum += v[i];
  return sum;
}

// Pixels a patch's gradient needs on each side: one for the binomial smoothing, one for Sobel.
constexpr int kGradientBorderPx = 2;

// Gradients of a square patch, computed once and shared by the iterations (only the weights
// move with the estimate): Sobel of the patch smoothed by a 3x3 binomial ([1 2 1] / 4 each way).
// Sobel alone differentiates across an edge with [-1 0 1], which undersamples an edge blurred
// by less than about a pixel; the fit weighs each pixel by its squared gradient, so along an
// edge close to a pixel row or column (every pixel at the same sub-pixel phase) it is drawn
// towards the nearest pixel centre or boundary, by 0.035 px at worst for a 0.5 px blur
// (corner_refinement_test). On the ChArUco bench's views, noise-free, the corners whose edges
// lie within 2 degrees of the axes had four times the median error of those at 20 degrees or
// more, largest at phases 0.25 and 0.75. Smoothing first took that median from 0.023 to 0.016
// px and the bench's 95th percentile from 0.034 to 0.027 px.
// The patch's pixels and a two-pixel border are copied into rows of one pitch, so that one
// branch-free loop over the whole copy (which the compiler runs on many pixels at once) gives
// every value: a loop per row would spend most of its time on the last few pixels of each.
// The border columns get values that wrap from row to row; no window uses them.
class GradientPatch {
 public:
  // The buffers are the caller's, reused from patch to patch.
  GradientPatch(std::vector<std::uint8_t>* grey, std::vector<std::uint16_t>* smoothed,
                std::vector<float>* gradients)
      : grey_(grey), smoothed_(smoothed), gradients_(gradients) {}

  // Covers pixels within `radius` of (cx, cy), clipped to where the gradient is defined.
  WAYMARK_SIMD_CLONES void fill(const GrayImageView& image, int cx, int cy, int radius) {
    constexpr int b = kGradientBorderPx;
    cx_ = cx;
    cy_ = cy;
    x0_ = std::max(b, cx - radius);
    y0_ = std::max(b, cy - radius);
    x1_ = std::min(image.width - 1 - b, cx + radius);
    y1_ = std::min(image.height - 1 - b, cy + radius);
    pitch_ = std::max(0, x1_ - x0_ + 1) + 2 * b;
    const std::size_t rows = static_cast<std::size_t>(std::max(0, y1_ - y0_ + 1)) + 2 * b;
    const std::size_t size = rows * pitch_;
    if (grey_->size() < size) grey_->resize(size);
    if (smoothed_->size() < size) smoothed_->resize(size);
    // kLanes spare floats: a row's last vector may reach past the patch (with zero weight).
    if (gradients_->size() < 2 * (size + kLanes)) gradients_->resize(2 * (size + kLanes));
    for (int y = y0_ - b; y <= y1_ + b; ++y) {
      std::memcpy(grey_->data() + (y - y0_ + b) * pitch_, image.row(y) + x0_ - b, pitch_);
    }
    gy_ = gradients_->data() + size + kLanes;
    smooth(grey_->data(), static_cast<int>(size), smoothed_->data());
    sobel(smoothed_->data(), static_cast<int>(size), gradients_->data(), gy_);
  }
  bool covers(int x0, int y0, int x1, int y1) const {
    return x0 >= x0_ && y0 >= y0_ && x1 <= x1_ && y1 <= y1_;
  }
  // The gradients of pixel x onwards in row y.
  const float* gx_row(int y, int x) const { return gradients_->data() + index(x, y); }
  const float* gy_row(int y, int x) const { return gy_ + index(x, y); }
  int centre_x() const { return cx_; }
  int centre_y() const { return cy_; }

 private:
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y - y0_ + kGradientBorderPx) * pitch_ +
           (x - x0_ + kGradientBorderPx);
  }
  // The 3x3 binomial sum (16 times the mean, at most 4080) of every copied pixel that has both
  // vertical neighbours in the copy.
  void smooth(const std::uint8_t* __restrict grey, int size, std::uint16_t* __restrict out) const {
    const int p = pitch_;
    for (int i = p + 1; i < size - p - 1; ++i) {
      const int up = grey[i - p - 1] + 2 * grey[i - p] + grey[i - p + 1];
      const int middle = grey[i - 1] + 2 * grey[i] + grey[i + 1];
      const int down = grey[i + p - 1] + 2 * grey[i + p] + grey[i + p + 1];
      out[i] = static_cast<std::uint16_t>(up + 2 * middle + down);
    }
  }
  // Sobel gx and gy of every smoothed pixel that has both vertical neighbours smoothed. Their
  // scale (16 times Sobel's) does not matter: the fit is the same for any.
  void sobel(const std::uint16_t* __restrict s, int size, float* __restrict gx,
             float* __restrict gy) const {
    const int p = pitch_;
    for (int i = 2 * p + 2; i < size - 2 * p - 2; ++i) {
      const int up_left = s[i - p - 1], up = s[i - p], up_right = s[i - p + 1];
      const int down_left = s[i + p - 1], down = s[i + p], down_right = s[i + p + 1];
      gx[i] = static_cast<float>((up_right + 2 * s[i + 1] + down_right) -
                                 (up_left + 2 * s[i - 1] + down_left));
      gy[i] =
          static_cast<float>((down_left + 2 * down + down_right) - (up_left + 2 * up + up_right));
    }
  }

  std::vector<std::uint8_t>* grey_;
  std::vector<std::uint16_t>* smoothed_;
  std::vector<float>* gradients_;  // gx, kLanes spare floats, gy, kLanes spare floats
  float* gy_ = nullptr;
  int cx_ = 0, cy_ = 0;
  int x0_ = 0, y0_ = 0, x1_ = -1, y1_ = -1, pitch_ = 0;
};

// The fit's weighted sums over the window (weights v, gradients g, positions r relative to the
// patch's centre), each as eight partial sums.
struct WindowSums {
  Vector8 one{}, rx{}, ry{};          // sum v, sum v rx, sum v ry
  Vector8 gx{}, gy{};                 // sum v g
  Vector8 gx_rx{}, gx_ry{};           // sum v gx r
  Vector8 gy_rx{}, gy_ry{};           // sum v gy r
  Vector8 gx_gx{}, gx_gy{}, gy_gy{};  // sum v g g^T
  Vector8 gx_gr{}, gy_gr{};           // sum v g (g . r)
};

// The largest width (and height) of a window.
constexpr int kMaxWindowSpan = 2 * kMaxRefinementHalfWindowPx + 2;

// The window of one iteration: rows [y0, y1], row y spanning pixels [first_x[y - y0],
// last_x[y - y0]] (none when first > last); pixel (x, y) weighs weight_x[x - x0] * weight_y[y -
// y0] - edge_weight, or nothing when that is negative.
struct Window {
  int x0, y0, y1;
  const int* first_x;
  const int* last_x;
  const float* weight_x;  // kLanes spare entries after the window's last column
  const float* weight_y;
  float edge_weight;  // subtracted from every weight (those below it count as zero)
};

// The sums over the window, eight pixels of a row at a time; lanes past a row's end get zero
// weight.
WAYMARK_SIMD_CLONES WindowSums sum_window(const GradientPatch& patch, const Window& window) {
  WindowSums s;
  for (int y = window.y0; y <= window.y1; ++y) {
    const int xa = window.first_x[y - window.y0], xb = window.last_x[y - window.y0];
    const float* gx_row = patch.gx_row(y, xa);
    const float* gy_row = patch.gy_row(y, xa);
    const float* weight_x = window.weight_x + (xa - window.x0);
    const float weight_y = window.weight_y[y - window.y0];
    const float last = static_cast<float>(xb - xa);
    const float ry = static_cast<float>(y - patch.centre_y());
    const float rx_first = static_cast<float>(xa - patch.centre_x());
    for (int i = 0; i <= xb - xa; i += kLanes) {
      Vector8 gx, gy, weight;
      __builtin_memcpy(&gx, gx_row + i, sizeof gx);
      __builtin_memcpy(&gy, gy_row + i, sizeof gy);
      __builtin_memcpy(&weight, weight_x + i, sizeof weight);
      const Vector8 lane = kLaneIndex + static_cast<float>(i);
      const Vector8 tapered = weight * weight_y - window.edge_weight;
      const Vector8 v = lane <= last && tapered > 0 ? tapered : Vector8{};
      const Vector8 rx = lane + rx_first;
      const Vector8 v_rx = v * rx, v_ry = v * ry;
      s.one += v;
      s.rx += v_rx;
      s.ry += v_ry;
      s.gx += v * gx;
      s.gy += v * gy;
      s.gx_rx += v_rx * gx;
      s.gx_ry += v_ry * gx;
      s.gy_rx += v_rx * gy;
      s.gy_ry += v_ry * gy;
      const Vector8 gxx = gx * gx, gxy = gx * gy, gyy = gy * gy;
      s.gx_gx += v * gxx;
      s.gx_gy += v * gxy;
      s.gy_gy += v * gyy;
      // g (g . r) = (gx gx rx + gx gy ry, gx gy rx + gy gy ry)
      s.gx_gr += v_rx * gxx + v_ry * gxy;
      s.gy_gr += v_rx * gxy + v_ry * gyy;
    }
  }
  return s;
}

// Gaussian weights exp(-d^2 / (2 sigma^2)) computed from consecutive ratios, since each weight
// is the one before times a ratio that itself shrinks by a constant factor: two exponentials
// per window axis and iteration, and one per corner, instead of one per pixel.
class GaussianWeights {
 public:
  explicit GaussianWeights(double inv_two_sigma2)
      : inv_two_sigma2_(inv_two_sigma2), ratio_step_(std::exp(-2 * inv_two_sigma2)) {}

  // out[i] = exp(-(first + i - centre)^2 * inv_two_sigma2) for i in [0, count).
  void fill(int first, int count, double centre, float* out) const {
    const double d = first - centre;
    double weight = std::exp(-d * d * inv_two_sigma2_);
    // weight(k + 1) / weight(k) = exp(-(2 (k - centre) + 1) inv_two_sigma2), itself multiplied
    // by exp(-2 inv_two_sigma2) at every step.
    double ratio = std::exp(-(2 * d + 1) * inv_two_sigma2_);
    for (int i = 0; i < count; ++i) {
      out[i] = static_cast<float>(weight);
      weight *= ratio;
      ratio *= ratio_step_;
    }
  }

 private:
  double inv_two_sigma2_;
  double ratio_step_;
};

}  // namespace

std::optional<Eigen::Vector2d> CornerRefiner::refine(const GrayImageView& image,
                                                     const Eigen::Vector2d& initial_px,
                                                     const CornerRefinementOptions& options) {
  const int w = std::clamp(options.half_window_px, 1, kMaxRefinementHalfWindowPx);
  const double radius_px = w + 0.5;
  // Gaussian weights with sigma = w/2, less their value at radius_px (e^-2.25 for a 4 px
  // window) and none past it: they fall to zero at the window's edge, so the window is round
  // about the estimate itself and the fit a continuous function of it. The window used to be
  // cut on whole pixels about the pixel nearest the estimate, its edge pixels weighing e^-2;
  // the cut was off-centre by up to half a pixel, which drew the corner of a junction blurred by
  // 2 px up to 0.04 px off (corner_refinement_test), and an estimate near a half pixel could
  // flip between two windows whose fits were 0.03 px apart.
  const double inv_two_sigma2 = 1.0 / (2.0 * (0.5 * w) * (0.5 * w));
  const GaussianWeights gaussian(inv_two_sigma2);
  const float edge_weight = static_cast<float>(std::exp(-radius_px * radius_px * inv_two_sigma2));
  // Room for the estimate to move before the gradients must be recomputed: the estimate from the
  // coarse level is within about a pixel, and a patch pixel costs more than a window pixel.
  constexpr int kPatchMarginPx = 2;
  GradientPatch patch(&grey_, &smoothed_, &gradients_);
  // The fit of a window centred on the estimate overshoots the corner: each move is about 0.28
  // of the one before and reverses it (measured on the bench's board frames; 0.23 on the
  // ChArUco bench's views since the window is round about the estimate), so the estimate
  // zigzags into the point whose window's fit is itself. Taking a fraction of each move damps
  // the zigzag and needs fewer iterations; 1 / (1 + 0.28) = 0.78 would cancel it, but stops
  // short enough of the fixed point to move the bench's corner errors by 0.0005 px, 0.84 by at
  // most 0.0003 px. It converges to the same point for any ratio in (-1.38, 1).
  constexpr double kStepFraction = 0.84;
  Eigen::Vector2d corner = initial_px;
  for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
    // The window: the pixels within radius_px of the estimate where the gradient is defined
    // (kGradientBorderPx from the image's sides).
    constexpr int b = kGradientBorderPx;
    const int x0 = std::max(b, static_cast<int>(std::ceil(corner.x() - radius_px)));
    const int x1 =
        std::min(image.width - 1 - b, static_cast<int>(std::floor(corner.x() + radius_px)));
    const int y0 = std::max(b, static_cast<int>(std::ceil(corner.y() - radius_px)));
    const int y1 =
        std::min(image.height - 1 - b, static_cast<int>(std::floor(corner.y() + radius_px)));
    if (x0 >= x1 || y0 >= y1) return std::nullopt;
    if (!patch.covers(x0, y0, x1, y1)) {
      patch.fill(image, static_cast<int>(std::lround(corner.x())),
                 static_cast<int>(std::lround(corner.y())), w + kPatchMarginPx);
    }
    std::array<int, kMaxWindowSpan> first_x, last_x;
    for (int y = y0; y <= y1; ++y) {
      const double dy = y - corner.y();
      const double half_px = std::sqrt(std::max(0.0, radius_px * radius_px - dy * dy));
      first_x[y - y0] = std::max(x0, static_cast<int>(std::ceil(corner.x() - half_px)));
      last_x[y - y0] = std::min(x1, static_cast<int>(std::floor(corner.x() + half_px)));
    }
    // The Gaussian is separable: a row and a column of weights instead of (2w+1)^2. weight_x
    // has kLanes spare entries for the last vector of a row.
    std::array<float, kMaxWindowSpan + kLanes> weight_x{};
    std::array<float, kMaxWindowSpan> weight_y;
    gaussian.fill(x0, x1 - x0 + 1, corner.x(), weight_x.data());
    gaussian.fill(y0, y1 - y0 + 1, corner.y(), weight_y.data());
    const WindowSums lanes = sum_window(patch, {x0, y0, y1, first_x.data(), last_x.data(),
                                                weight_x.data(), weight_y.data(), edge_weight});
    const double weight_sum = horizontal_sum(lanes.one);
    const Eigen::Vector2d gradient_sum(horizontal_sum(lanes.gx), horizontal_sum(lanes.gy));
    const Eigen::Vector2d position_sum(horizontal_sum(lanes.rx), horizontal_sum(lanes.ry));
    Eigen::Matrix2d normal;  // sum w g g^T
    const double gx_gy = horizontal_sum(lanes.gx_gy);
    normal << horizontal_sum(lanes.gx_gx), gx_gy, gx_gy, horizontal_sum(lanes.gy_gy);
    // sum w g g^T r
    Eigen::Vector2d rhs(horizontal_sum(lanes.gx_gr), horizontal_sum(lanes.gy_gr));
    Eigen::Matrix2d gradient_position;  // sum w g r^T
    gradient_position << horizontal_sum(lanes.gx_rx), horizontal_sum(lanes.gx_ry),
        horizontal_sum(lanes.gy_rx), horizontal_sum(lanes.gy_ry);
    // A junction's own gradients cancel over a window centred on it (the pattern is
    // point-symmetric), so their weighted mean is what uneven lighting (a gradient, a hot spot)
    // adds; fitting g - mean instead of g removes its pull on the corner:
    // sum w (g-m)(g-m)^T = N - W m m^T, and sum w (g-m)(g-m)^T x = b - M m - m tr(M) + m m^T X.
    const Eigen::Vector2d mean_gradient = gradient_sum / weight_sum;
    normal -= weight_sum * mean_gradient * mean_gradient.transpose();
    rhs += -gradient_position * mean_gradient - mean_gradient * gradient_position.trace() +
           mean_gradient * mean_gradient.dot(position_sum);
    // Both edge directions must be present: the smaller eigenvalue of the structure tensor
    // must not vanish against the larger one.
    const double trace = normal.trace();
    const double det = normal.determinant();
    if (!(trace > 0) || det < 1e-3 * trace * trace) return std::nullopt;
    const Eigen::Vector2d fit =
        Eigen::Vector2d(patch.centre_x(), patch.centre_y()) + normal.inverse() * rhs;
    const Eigen::Vector2d next = corner + kStepFraction * (fit - corner);
    const double moved = (next - corner).norm();
    corner = next;
    if ((corner - initial_px).cwiseAbs().maxCoeff() > w + 1) return std::nullopt;
    if (moved < options.convergence_px) break;
  }
  return corner;
}

}  // namespace waymark::internal
