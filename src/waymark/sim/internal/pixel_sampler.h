#pragma once
// The value of one output pixel: the mean of the scene over the pixel's square (a box filter),
// given the pixel's four corners on the normalised image plane. Two ways to get it: regular
// sub-grid sampling, and the exact area integral over the print's pixels for edge pixels.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include <waymark/sim/internal/placed_target.h>

namespace waymark::sim_internal {

// A pixel's corners on the normalised image plane: (u - 0.5, v - 0.5), (u + 0.5, v - 0.5),
// (u - 0.5, v + 0.5), (u + 0.5, v + 0.5). Inside the pixel the plane is interpolated
// bilinearly between them (exact for a pinhole camera).
struct PixelCorners {
  Eigen::Vector2d c00, c10, c01, c11;
};

class PixelSampler {
 public:
  explicit PixelSampler(const std::vector<PlacedTarget>& targets) : targets_(targets) {}

  // Mean of grid x grid samples at (u + (k + 0.5) / grid - 0.5, v + (l + 0.5) / grid - 0.5),
  // each the nearest of `candidates` hit there or else `background`. `mixed` tells whether the
  // samples disagreed.
  float sample_grid(const PixelCorners& corners, const std::vector<int>& candidates,
                    float background, int grid, bool& mixed) const;

  // The exact mean over the pixel when only `target` can be seen in it: the area of the pixel
  // covered by each print pixel, clipped polygon by polygon on the normalised plane, the rest
  // `background`. Nullopt when that is not cheap or not well defined (the pixel spans many
  // print pixels, or reaches the plane's horizon); sample on a grid then.
  std::optional<float> exact_mean(const PixelCorners& corners, int target, float background) const;

 private:
  const std::vector<PlacedTarget>& targets_;
};

}  // namespace waymark::sim_internal
