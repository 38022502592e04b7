#pragma once
// Bilinear grey lookup at a sub-pixel position ((0,0) = centre of the top-left pixel), shared by
// the detectors: the checkerboard's ring tests and orientation, the markers' cell sampling and
// edge profiles.

#include <algorithm>
#include <cstdint>
#include <optional>

#include <waymark/core/image_view.h>

namespace waymark {

// Whether (x, y) lies inside the pixel centres' hull [0, W-1] x [0, H-1], where bilinear lookup
// needs no border rule.
inline bool inside_for_bilinear(const GrayImageView& image, double x, double y) {
  return x >= 0 && y >= 0 && x <= image.width - 1 && y <= image.height - 1;
}

// The interpolated grey at (x, y), which must be inside_for_bilinear (images at least 2x2).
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

// The same, or nullopt outside the hull or on an image smaller than 2x2.
inline std::optional<double> bilinear_or_none(const GrayImageView& image, double x, double y) {
  if (image.width < 2 || image.height < 2 || !inside_for_bilinear(image, x, y)) {
    return std::nullopt;
  }
  return sample_bilinear(image, x, y);
}

}  // namespace waymark
