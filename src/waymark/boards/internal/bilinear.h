#pragma once
// Bilinear sampling of a grayscale image at sub-pixel positions (pixel centres at integers,
// DESIGN.md's convention).

#include <cmath>

#include <waymark/core/image_view.h>

namespace waymark::internal {

inline bool inside_for_bilinear(const GrayImageView& image, double x, double y) {
  return x >= 0 && y >= 0 && x <= image.width - 1 && y <= image.height - 1;
}

// The caller guarantees inside_for_bilinear(image, x, y).
inline double sample_bilinear(const GrayImageView& image, double x, double y) {
  const int x0 = std::min(static_cast<int>(x), image.width - 2);
  const int y0 = std::min(static_cast<int>(y), image.height - 2);
  const double fx = x - x0, fy = y - y0;
  const std::uint8_t* r0 = image.row(y0) + x0;
  const std::uint8_t* r1 = image.row(y0 + 1) + x0;
  const double top = r0[0] + fx * (r0[1] - r0[0]);
  const double bottom = r1[0] + fx * (r1[1] - r1[0]);
  return top + fy * (bottom - top);
}

}  // namespace waymark::internal
