#include <waymark/boards/internal/corner_refinement.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Dense>

namespace waymark::internal {

namespace {

// Sobel gradients of a square patch, computed once and shared by the iterations (only the
// weights move with the estimate).
class GradientPatch {
 public:
  // Covers pixels within `radius` of (cx, cy), clipped to where Sobel is defined.
  void fill(const GrayImageView& image, int cx, int cy, int radius) {
    x0_ = std::max(1, cx - radius);
    y0_ = std::max(1, cy - radius);
    x1_ = std::min(image.width - 2, cx + radius);
    y1_ = std::min(image.height - 2, cy + radius);
    stride_ = std::max(0, x1_ - x0_ + 1);
    gx_.resize(static_cast<std::size_t>(stride_) * std::max(0, y1_ - y0_ + 1));
    gy_.resize(gx_.size());
    for (int y = y0_; y <= y1_; ++y) {
      const std::uint8_t* up = image.row(y - 1);
      const std::uint8_t* mid = image.row(y);
      const std::uint8_t* down = image.row(y + 1);
      float* gx = &gx_[(y - y0_) * stride_ - x0_];
      float* gy = &gy_[(y - y0_) * stride_ - x0_];
      for (int x = x0_; x <= x1_; ++x) {
        gx[x] = static_cast<float>((up[x + 1] + 2 * mid[x + 1] + down[x + 1]) -
                                   (up[x - 1] + 2 * mid[x - 1] + down[x - 1]));
        gy[x] = static_cast<float>((down[x - 1] + 2 * down[x] + down[x + 1]) -
                                   (up[x - 1] + 2 * up[x] + up[x + 1]));
      }
    }
  }
  bool covers(int x0, int y0, int x1, int y1) const {
    return x0 >= x0_ && y0 >= y0_ && x1 <= x1_ && y1 <= y1_;
  }
  float gx(int x, int y) const { return gx_[(y - y0_) * stride_ + (x - x0_)]; }
  float gy(int x, int y) const { return gy_[(y - y0_) * stride_ + (x - x0_)]; }

 private:
  int x0_ = 0, y0_ = 0, x1_ = -1, y1_ = -1, stride_ = 0;
  std::vector<float> gx_, gy_;
};

}  // namespace

std::optional<Eigen::Vector2d> refine_corner(const GrayImageView& image,
                                             const Eigen::Vector2d& initial_px,
                                             const CornerRefinementOptions& options) {
  const int w = std::clamp(options.half_window_px, 1, kMaxRefinementHalfWindowPx);
  // Gaussian weights with sigma = w/2 fall to e^-2 at the window's edge, so the window's square
  // cut-off barely matters and the estimate stays symmetric about the current corner.
  const double inv_two_sigma2 = 1.0 / (2.0 * (0.5 * w) * (0.5 * w));
  // Room for the estimate to move before the gradients must be recomputed.
  const int patch_margin = std::max(2, w / 2);
  GradientPatch patch;
  Eigen::Vector2d corner = initial_px;
  for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
    const int cx = static_cast<int>(std::lround(corner.x()));
    const int cy = static_cast<int>(std::lround(corner.y()));
    // Sobel needs one pixel on each side.
    const int x0 = std::max(1, cx - w), x1 = std::min(image.width - 2, cx + w);
    const int y0 = std::max(1, cy - w), y1 = std::min(image.height - 2, cy + w);
    if (x0 >= x1 || y0 >= y1) return std::nullopt;
    if (!patch.covers(x0, y0, x1, y1)) patch.fill(image, cx, cy, w + patch_margin);
    // The Gaussian is separable: 2(2w+1) exponentials per iteration instead of (2w+1)^2.
    std::array<double, 2 * kMaxRefinementHalfWindowPx + 1> weight_x, weight_y;
    for (int x = x0; x <= x1; ++x) {
      const double dx = x - corner.x();
      weight_x[x - x0] = std::exp(-dx * dx * inv_two_sigma2);
    }
    for (int y = y0; y <= y1; ++y) {
      const double dy = y - corner.y();
      weight_y[y - y0] = std::exp(-dy * dy * inv_two_sigma2);
    }
    // Sums over the window, positions relative to (cx, cy) for precision.
    double weight_sum = 0;
    Eigen::Vector2d gradient_sum = Eigen::Vector2d::Zero();       // sum w g
    Eigen::Vector2d position_sum = Eigen::Vector2d::Zero();       // sum w x
    Eigen::Matrix2d normal = Eigen::Matrix2d::Zero();             // sum w g g^T
    Eigen::Vector2d rhs = Eigen::Vector2d::Zero();                // sum w g g^T x
    Eigen::Matrix2d gradient_position = Eigen::Matrix2d::Zero();  // sum w g x^T
    for (int y = y0; y <= y1; ++y) {
      const double ry = y - cy;
      // A round window: its corners would add little weight (e^-4) but a quarter of the work.
      const int half_row =
          static_cast<int>(std::sqrt(std::max(0.0, (w + 0.5) * (w + 0.5) - ry * ry)));
      for (int x = std::max(x0, cx - half_row); x <= std::min(x1, cx + half_row); ++x) {
        const double weight = weight_x[x - x0] * weight_y[y - y0];
        const Eigen::Vector2d g(patch.gx(x, y), patch.gy(x, y));
        const Eigen::Vector2d r(x - cx, ry);
        const Eigen::Vector2d wg = weight * g;
        weight_sum += weight;
        gradient_sum += wg;
        position_sum += weight * r;
        normal += wg * g.transpose();
        rhs += wg * g.dot(r);
        gradient_position += wg * r.transpose();
      }
    }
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
    const Eigen::Vector2d next = Eigen::Vector2d(cx, cy) + normal.inverse() * rhs;
    const double moved = (next - corner).norm();
    corner = next;
    if ((corner - initial_px).cwiseAbs().maxCoeff() > w + 1) return std::nullopt;
    if (moved < options.convergence_px) break;
  }
  return corner;
}

}  // namespace waymark::internal
