#include <waymark/boards/internal/corner_refinement.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Dense>

#include <waymark/core/simd_clones.h>

namespace waymark::internal {

namespace {

// What the fit sums over the window, per pixel, with positions r relative to the patch's
// centre. Every iteration sums the same products with new weights, so they are computed once
// per patch, 16 floats per pixel: a weighted sum is two AVX (four SSE) multiply-adds a pixel.
enum Product {
  kOne,   // 1
  kGx,    // gx
  kGy,    // gy
  kRx,    // rx
  kRy,    // ry
  kGxGx,  // gx gx
  kGxGy,  // gx gy
  kGyGy,  // gy gy
  kGxGr,  // gx (g . r)
  kGyGr,  // gy (g . r)
  kGxRx,  // gx rx
  kGxRy,  // gx ry
  kGyRx,  // gy rx
  kGyRy,  // gy ry
  kProducts
};
// The products of one pixel as two 8-float vectors (GCC/Clang vector extension; without AVX the
// compiler splits each into two SSE vectors), so the weighted sums run across the products of a
// pixel rather than across pixels.
typedef float Vector8 __attribute__((vector_size(32)));
struct Lanes {
  Vector8 low, high;  // not initialised: the patch writes every lane of every pixel
  float operator[](int i) const { return i < 8 ? low[i] : high[i - 8]; }
};
static_assert(kProducts <= 16);

// Sobel gradients of a square patch and their products, computed once and shared by the
// iterations (only the weights move with the estimate).
class GradientPatch {
 public:
  // Covers pixels within `radius` of (cx, cy), clipped to where Sobel is defined.
  WAYMARK_SIMD_CLONES void fill(const GrayImageView& image, int cx, int cy, int radius) {
    cx_ = cx;
    cy_ = cy;
    x0_ = std::max(1, cx - radius);
    y0_ = std::max(1, cy - radius);
    x1_ = std::min(image.width - 2, cx + radius);
    y1_ = std::min(image.height - 2, cy + radius);
    stride_ = std::max(0, x1_ - x0_ + 1);
    const std::size_t size = static_cast<std::size_t>(stride_) * std::max(0, y1_ - y0_ + 1);
    if (size > capacity_) {
      products_.reset(new Lanes[size]);
      capacity_ = size;
    }
    for (int y = y0_; y <= y1_; ++y) {
      const std::uint8_t* up = image.row(y - 1);
      const std::uint8_t* mid = image.row(y);
      const std::uint8_t* down = image.row(y + 1);
      const std::size_t row = static_cast<std::size_t>(y - y0_) * stride_;
      const float ry = static_cast<float>(y - cy);
      for (int x = x0_; x <= x1_; ++x) {
        const float gx = static_cast<float>((up[x + 1] + 2 * mid[x + 1] + down[x + 1]) -
                                            (up[x - 1] + 2 * mid[x - 1] + down[x - 1]));
        const float gy = static_cast<float>((down[x - 1] + 2 * down[x] + down[x + 1]) -
                                            (up[x - 1] + 2 * up[x] + up[x + 1]));
        const float rx = static_cast<float>(x - cx);
        const float gr = gx * rx + gy * ry;
        // In the order of enum Product.
        Lanes& p = products_[row + static_cast<std::size_t>(x - x0_)];
        p.low = Vector8{1, gx, gy, rx, ry, gx * gx, gx * gy, gy * gy};
        p.high = Vector8{gx * gr, gy * gr, gx * rx, gx * ry, gy * rx, gy * ry, 0, 0};
      }
    }
  }
  bool covers(int x0, int y0, int x1, int y1) const {
    return x0 >= x0_ && y0 >= y0_ && x1 <= x1_ && y1 <= y1_;
  }
  // Adds weight_x[x - x_first] * weight_y * products over x in [x_first, x_last] of row y to
  // `sums`.
  void accumulate_row(int y, int x_first, int x_last, const float* weight_x, float weight_y,
                      Lanes* sums) const {
    const std::size_t begin =
        static_cast<std::size_t>(y - y0_) * stride_ + static_cast<std::size_t>(x_first - x0_);
    weighted_sum(products_.get() + begin, weight_x, weight_y, x_last - x_first + 1, sums);
  }
  int centre_x() const { return cx_; }
  int centre_y() const { return cy_; }

 private:
  WAYMARK_SIMD_CLONES static void weighted_sum(const Lanes* products, const float* weight_x,
                                               float weight_y, int count, Lanes* sums) {
    Vector8 low{}, high{};
    for (int i = 0; i < count; ++i) {
      low += weight_x[i] * products[i].low;
      high += weight_x[i] * products[i].high;
    }
    sums->low += weight_y * low;
    sums->high += weight_y * high;
  }

  int cx_ = 0, cy_ = 0;
  int x0_ = 0, y0_ = 0, x1_ = -1, y1_ = -1, stride_ = 0;
  std::unique_ptr<Lanes[]> products_;  // stride_ x rows, uninitialised beyond what fill() wrote
  std::size_t capacity_ = 0;
};

// out[i] = exp(-(first + i - centre)^2 * inv_two_sigma2) for i in [0, count), by the recurrence
// of consecutive ratios (three exponentials in all instead of `count`).
void gaussian_weights(int first, int count, double centre, double inv_two_sigma2, float* out) {
  const double d = first - centre;
  double weight = std::exp(-d * d * inv_two_sigma2);
  // weight(k + 1) / weight(k) = exp(-(2 (k - centre) + 1) inv_two_sigma2), itself multiplied by
  // exp(-2 inv_two_sigma2) at every step.
  double ratio = std::exp(-(2 * d + 1) * inv_two_sigma2);
  const double ratio_step = std::exp(-2 * inv_two_sigma2);
  for (int i = 0; i < count; ++i) {
    out[i] = static_cast<float>(weight);
    weight *= ratio;
    ratio *= ratio_step;
  }
}

}  // namespace

std::optional<Eigen::Vector2d> refine_corner(const GrayImageView& image,
                                             const Eigen::Vector2d& initial_px,
                                             const CornerRefinementOptions& options) {
  const int w = std::clamp(options.half_window_px, 1, kMaxRefinementHalfWindowPx);
  // Gaussian weights with sigma = w/2 fall to e^-2 at the window's edge, so the window's square
  // cut-off barely matters and the estimate stays symmetric about the current corner.
  const double inv_two_sigma2 = 1.0 / (2.0 * (0.5 * w) * (0.5 * w));
  // Room for the estimate to move before the gradients must be recomputed: the estimate from the
  // coarse level is within about a pixel, and a patch pixel costs more than a window pixel.
  constexpr int kPatchMarginPx = 2;
  GradientPatch patch;
  Eigen::Vector2d corner = initial_px;
  for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
    const int cx = static_cast<int>(std::lround(corner.x()));
    const int cy = static_cast<int>(std::lround(corner.y()));
    // Sobel needs one pixel on each side.
    const int x0 = std::max(1, cx - w), x1 = std::min(image.width - 2, cx + w);
    const int y0 = std::max(1, cy - w), y1 = std::min(image.height - 2, cy + w);
    if (x0 >= x1 || y0 >= y1) return std::nullopt;
    if (!patch.covers(x0, y0, x1, y1)) patch.fill(image, cx, cy, w + kPatchMarginPx);
    // The Gaussian is separable: a row and a column of weights instead of (2w+1)^2.
    std::array<float, 2 * kMaxRefinementHalfWindowPx + 1> weight_x, weight_y;
    gaussian_weights(x0, x1 - x0 + 1, corner.x(), inv_two_sigma2, weight_x.data());
    gaussian_weights(y0, y1 - y0 + 1, corner.y(), inv_two_sigma2, weight_y.data());
    // Sums over the window, positions relative to the patch's centre.
    Lanes sums{Vector8{}, Vector8{}};
    for (int y = y0; y <= y1; ++y) {
      const double ry = y - cy;
      // A round window: its corners would add little weight (e^-4) but a quarter of the work.
      const int half_row =
          static_cast<int>(std::sqrt(std::max(0.0, (w + 0.5) * (w + 0.5) - ry * ry)));
      const int xa = std::max(x0, cx - half_row), xb = std::min(x1, cx + half_row);
      if (xa <= xb) patch.accumulate_row(y, xa, xb, &weight_x[xa - x0], weight_y[y - y0], &sums);
    }
    const double weight_sum = sums[kOne];
    const Eigen::Vector2d gradient_sum(sums[kGx], sums[kGy]);  // sum w g
    const Eigen::Vector2d position_sum(sums[kRx], sums[kRy]);  // sum w r
    Eigen::Matrix2d normal;                                    // sum w g g^T
    normal << sums[kGxGx], sums[kGxGy], sums[kGxGy], sums[kGyGy];
    Eigen::Vector2d rhs(sums[kGxGr], sums[kGyGr]);  // sum w g g^T r
    Eigen::Matrix2d gradient_position;              // sum w g r^T
    gradient_position << sums[kGxRx], sums[kGxRy], sums[kGyRx], sums[kGyRy];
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
    const Eigen::Vector2d next =
        Eigen::Vector2d(patch.centre_x(), patch.centre_y()) + normal.inverse() * rhs;
    const double moved = (next - corner).norm();
    corner = next;
    if ((corner - initial_px).cwiseAbs().maxCoeff() > w + 1) return std::nullopt;
    if (moved < options.convergence_px) break;
  }
  return corner;
}

}  // namespace waymark::internal
