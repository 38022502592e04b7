#pragma once
// Sub-pixel location of a checkerboard corner at full resolution: the point that best fits
// the edge lines through it, in the manner of Foerstner & Guelch, "A fast operator for
// detection and precise location of distinct points, corners and centres of circular
// features", ISPRS 1987. Every image gradient g_i at pixel x_i is perpendicular to the edge
// line through x_i, and every edge line near an X-junction passes through the corner c, so c
// minimises sum_i w_i (g_i . (c - x_i))^2: a 2x2 linear system. The Gaussian weights w_i are
// centred on the current estimate and fall to zero at the round window's edge, and the fit is
// iterated. Around a true X-junction the gradient field is point-symmetric, so blur cancels
// and the estimate is unbiased; the window is sized to the local square so that no other
// corner's edges enter it. For the same reason the junction's own gradients average to zero
// over the window, so their weighted mean is uneven lighting (a gradient, a hot spot) and is
// subtracted before the fit. The pixel grid is not symmetric about the corner: the gradients
// are Sobel's of the image smoothed by a 3x3 binomial, since on Sobel's alone an edge that is
// sharp and near a pixel row or column draws the corner towards the pixel grid.

#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include <waymark/core/image_view.h>

namespace waymark::internal {

constexpr int kMaxRefinementHalfWindowPx = 32;

struct CornerRefinementOptions {
  // The fit uses pixels within this distance plus half a pixel (a round window) of the
  // estimate; 1..32.
  int half_window_px = 4;
  int max_iterations = 8;
  double convergence_px = 0.01;  // stop when an iteration moves the estimate less than this
};

// Refines corners one after another, reusing its buffers (a board's corners need
// patches of about the same size). Not thread-safe: one per thread.
class CornerRefiner {
 public:
  // The refined corner, or nullopt when the fit is degenerate (no two edge directions) or the
  // estimate leaves the window it started in.
  std::optional<Eigen::Vector2d> refine(const GrayImageView& image,
                                        const Eigen::Vector2d& initial_px,
                                        const CornerRefinementOptions& options);

 private:
  // The current patch: its pixels, smoothed, and their gradients.
  std::vector<std::uint8_t> grey_;
  std::vector<std::uint16_t> smoothed_;
  std::vector<float> gradients_;
};

}  // namespace waymark::internal
