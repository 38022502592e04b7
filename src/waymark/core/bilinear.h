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

// The greys at (x0 + (k * spacing) * dx, y0 + (k * spacing) * dy) for k = first..last, into
// out[0 .. last - first], the same values as bilinear_or_none gives one by one; false when any of
// them is outside (out then holds nothing useful). Each coordinate moves monotonically with k, in
// floating point too, so the two ends decide for every point between: a profile across an edge
// pays for one test instead of one per sample.
inline bool sample_line(const GrayImageView& image, double x0, double y0, double dx, double dy,
                        double spacing, int first, int last, double* out) {
  if (image.width < 2 || image.height < 2) return false;
  auto x_at = [&](int k) { return x0 + (k * spacing) * dx; };
  auto y_at = [&](int k) { return y0 + (k * spacing) * dy; };
  if (!inside_for_bilinear(image, x_at(first), y_at(first)) ||
      !inside_for_bilinear(image, x_at(last), y_at(last))) {
    return false;
  }
  for (int k = first; k <= last; ++k) *out++ = sample_bilinear(image, x_at(k), y_at(k));
  return true;
}

}  // namespace waymark
