#include <waymark/sim/internal/pixel_sampler.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <waymark/core/plane_geometry.h>

namespace waymark::sim_internal {
namespace {

// Print pixels one output pixel may span for the exact integral; beyond that the print is
// finer than the image and grid sampling averages it well anyway.
constexpr int kMaxPrintPixels = 64;
constexpr int kMaxGrid = 64;  // Scene::edge_supersample's upper bound

using Vec2 = Eigen::Vector2d;

double polygon_area(const Vec2* points, int n) {
  return signed_polygon_area({points, static_cast<std::size_t>(n)});
}

// Sutherland-Hodgman: keeps the part of polygon `in` left of (or on) the line a -> b.
int clip_left_of(const Vec2* in, int n, const Vec2& a, const Vec2& b, Vec2* out) {
  const Vec2 edge = b - a;
  int m = 0;
  for (int i = 0; i < n; ++i) {
    const Vec2& p = in[i];
    const Vec2& q = in[i + 1 < n ? i + 1 : 0];
    const double dp = cross2(edge, p - a);
    const double dq = cross2(edge, q - a);
    if (dp >= 0) out[m++] = p;
    if ((dp >= 0) != (dq >= 0)) out[m++] = p + (dp / (dp - dq)) * (q - p);
  }
  return m;
}

// Area of the convex quadrilateral `quad` inside the convex, counter-clockwise `window`.
double overlap_area(const std::array<Vec2, 4>& quad, const std::array<Vec2, 4>& window) {
  // Each clip by a half-plane adds at most one vertex to a convex polygon.
  std::array<Vec2, 8> a;
  std::array<Vec2, 8> b;
  std::copy(quad.begin(), quad.end(), a.begin());
  int n = 4;
  for (int e = 0; e < 4 && n > 0; ++e) {
    n = clip_left_of(a.data(), n, window[e], window[e < 3 ? e + 1 : 0], b.data());
    std::swap(a, b);
  }
  return n >= 3 ? std::abs(polygon_area(a.data(), n)) : 0.0;
}

}  // namespace

float PixelSampler::sample_grid(const PixelCorners& corners, const std::vector<int>& candidates,
                                float background, int grid, bool& mixed) const {
  // The homography is linear in homogeneous coordinates, so the print-plane point of each
  // sample is the bilinear blend of the corners' images: two additions per sample.
  constexpr int kMaxCandidates = 8;
  std::array<std::array<Eigen::Vector3d, 4>, kMaxCandidates> mapped;
  const int count = std::min<int>(static_cast<int>(candidates.size()), kMaxCandidates);
  const auto lift = [](const Vec2& n) { return Eigen::Vector3d(n.x(), n.y(), 1.0); };
  for (int i = 0; i < count; ++i) {
    const Eigen::Matrix3d& g = targets_[candidates[i]].print_from_normalized();
    mapped[i] = {g * lift(corners.c00), g * lift(corners.c10), g * lift(corners.c01),
                 g * lift(corners.c11)};
  }
  std::array<float, kMaxGrid> value;
  std::array<double, kMaxGrid> nearest;
  float lo = std::numeric_limits<float>::infinity();
  float hi = -lo;
  double sum = 0;
  const double step = 1.0 / grid;
  for (int l = 0; l < grid; ++l) {
    const double fy = (l + 0.5) * step;
    std::fill_n(value.begin(), grid, background);
    std::fill_n(nearest.begin(), grid, 0.0);
    for (int i = 0; i < static_cast<int>(candidates.size()); ++i) {
      const PlacedTarget& target = targets_[candidates[i]];
      if (i >= kMaxCandidates) {
        // More overlapping targets than the fast path holds: the plain per-sample test.
        const Vec2 left = corners.c00 + fy * (corners.c01 - corners.c00);
        const Vec2 right = corners.c10 + fy * (corners.c11 - corners.c10);
        for (int k = 0; k < grid; ++k) {
          float grey;
          double inverse_depth;
          if (target.hit(left + ((k + 0.5) * step) * (right - left), grey, inverse_depth) &&
              inverse_depth > nearest[k]) {
            nearest[k] = inverse_depth;
            value[k] = grey;
          }
        }
        continue;
      }
      const auto& m = mapped[i];
      const Eigen::Vector3d left = m[0] + fy * (m[2] - m[0]);
      const Eigen::Vector3d delta = ((m[1] + fy * (m[3] - m[1])) - left) * step;
      Eigen::Vector3d h = left + 0.5 * delta;
      const double cols = target.cols();
      const double rows = target.rows();
      for (int k = 0; k < grid; ++k, h += delta) {
        if (!(h.z() > nearest[k])) continue;  // behind the camera, or a nearer hit already
        const double inv = 1.0 / h.z();
        const double c = h.x() * inv;
        const double r = h.y() * inv;
        if (!(c >= 0 && c < cols && r >= 0 && r < rows)) continue;
        nearest[k] = h.z();
        value[k] = target.grey(static_cast<int>(c), static_cast<int>(r));
      }
    }
    for (int k = 0; k < grid; ++k) {
      lo = std::min(lo, value[k]);
      hi = std::max(hi, value[k]);
      sum += value[k];
    }
  }
  mixed = hi > lo;
  return static_cast<float>(sum / (grid * grid));
}

std::optional<float> PixelSampler::exact_mean(const PixelCorners& corners, int target_index,
                                              float background) const {
  const PlacedTarget& target = targets_[target_index];
  double c_min = std::numeric_limits<double>::infinity(), c_max = -c_min;
  double r_min = c_min, r_max = -c_min;
  for (const Vec2& n : {corners.c00, corners.c10, corners.c01, corners.c11}) {
    const Eigen::Vector3d h = target.print_from_normalized() * Eigen::Vector3d(n.x(), n.y(), 1);
    if (!(h.z() > 0)) return std::nullopt;
    c_min = std::min(c_min, h.x() / h.z());
    c_max = std::max(c_max, h.x() / h.z());
    r_min = std::min(r_min, h.y() / h.z());
    r_max = std::max(r_max, h.y() / h.z());
  }
  const int c0 = static_cast<int>(std::max(0.0, std::floor(c_min)));
  const int c1 = static_cast<int>(std::min(target.cols() - 1.0, std::floor(c_max)));
  const int r0 = static_cast<int>(std::max(0.0, std::floor(r_min)));
  const int r1 = static_cast<int>(std::min(target.rows() - 1.0, std::floor(r_max)));
  if (c0 > c1 || r0 > r1) return background;
  // All four corners in one print pixel: the convex pixel lies wholly inside the convex print
  // pixel, the common case that needs no clipping.
  if (std::floor(c_min) == std::floor(c_max) && std::floor(r_min) == std::floor(r_max)) {
    return target.grey(c0, r0);
  }
  const int nc = c1 - c0 + 1;
  const int nr = r1 - r0 + 1;
  if (nc * nr > kMaxPrintPixels) return std::nullopt;
  // Inside the print and over print pixels of one grey (the inside of a checkerboard square
  // printed at several pixels per square): that grey, no clipping needed either.
  if (c_min >= 0 && c_max < target.cols() && r_min >= 0 && r_max < target.rows()) {
    const float first = target.grey(c0, r0);
    bool uniform = true;
    for (int r = r0; r <= r1 && uniform; ++r) {
      for (int c = c0; c <= c1 && uniform; ++c) uniform = target.grey(c, r) == first;
    }
    if (uniform) return first;
  }

  // Coordinates relative to one corner keep the tiny areas free of cancellation.
  const Vec2 origin = corners.c00;
  std::array<Vec2, 4> window = {Vec2::Zero(), corners.c10 - origin, corners.c11 - origin,
                                corners.c01 - origin};
  double window_area = polygon_area(window.data(), 4);
  if (window_area < 0) {
    std::reverse(window.begin(), window.end());
    window_area = -window_area;
  }
  if (!(window_area > 0)) return std::nullopt;

  // The print pixels' corners on the normalised plane; a homography keeps their sides straight.
  std::array<Vec2, (kMaxPrintPixels + 1) * 2> grid_points;
  for (int r = 0; r <= nr; ++r) {
    for (int c = 0; c <= nc; ++c) {
      const Eigen::Vector3d p = target.camera_from_print() * Eigen::Vector3d(c0 + c, r0 + r, 1);
      if (!(p.z() > 0)) return std::nullopt;
      grid_points[r * (nc + 1) + c] = p.head<2>() / p.z() - origin;
    }
  }
  double weighted = 0;
  double covered = 0;
  for (int r = 0; r < nr; ++r) {
    for (int c = 0; c < nc; ++c) {
      const std::array<Vec2, 4> cell = {
          grid_points[r * (nc + 1) + c], grid_points[r * (nc + 1) + c + 1],
          grid_points[(r + 1) * (nc + 1) + c + 1], grid_points[(r + 1) * (nc + 1) + c]};
      const double area = overlap_area(cell, window);
      weighted += area * target.grey(c0 + c, r0 + r);
      covered += area;
    }
  }
  const double uncovered = std::max(0.0, window_area - covered);
  return static_cast<float>((weighted + uncovered * background) / window_area);
}

}  // namespace waymark::sim_internal
