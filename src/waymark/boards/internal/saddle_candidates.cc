#include <waymark/boards/internal/saddle_candidates.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>

#include <waymark/core/simd_clones.h>

namespace waymark::internal {
namespace {

constexpr int kStep = 2;                // finite-difference spacing in pixels
constexpr int kTestedPerCandidate = 2;  // response maxima ring-tested per candidate kept

// 4 * R for row y (x in [kStep, width - kStep)). Integer arithmetic, exact (|4R| < 2^21, so the
// float it is stored as holds it exactly): the AVX2 clone multiplies 8 lanes at once and skips
// the six conversions per pixel that float inputs need.
WAYMARK_SIMD_CLONES void saddle_response_row(const GrayImageView& image, int y, float* out) {
  const std::uint8_t* up = image.row(y - kStep);
  const std::uint8_t* mid = image.row(y);
  const std::uint8_t* down = image.row(y + kStep);
  for (int x = kStep; x < image.width - kStep; ++x) {
    const int centre2 = 2 * mid[x];
    const int fxx = mid[x + kStep] + mid[x - kStep] - centre2;
    const int fyy = down[x] + up[x] - centre2;
    const int fxy2 = down[x + kStep] + up[x - kStep] - down[x - kStep] - up[x + kStep];
    // fxy2 is twice the diagonal difference, which balances the axis-aligned and the 45-degree
    // X-junction: both give 4*contrast^2.
    out[x] = static_cast<float>(fxy2 * fxy2 - 4 * fxx * fyy);
  }
}

// m[x] = max(r[x-1], r[x], r[x+1]) for x in [first, last].
WAYMARK_SIMD_CLONES void row_maxima_of(const float* r, int first, int last, float* m) {
  for (int x = first; x <= last; ++x) m[x] = std::max(r[x - 1], std::max(r[x], r[x + 1]));
}

// flags[x] = here[x] is at least `threshold` and the largest of its 3x3 neighbourhood, for x in
// [first, end); above/middle/below are the 3-maxima rows around `here`.
WAYMARK_SIMD_CLONES void flag_maxima(const float* here, const float* above, const float* middle,
                                     const float* below, float threshold, int first, int end,
                                     std::uint8_t* flags) {
  for (int x = first; x < end; ++x) {
    const float neighbourhood = std::max(above[x], std::max(middle[x], below[x]));
    flags[x] = static_cast<std::uint8_t>((here[x] >= threshold) & (here[x] >= neighbourhood));
  }
}

// Where the parabola through (-1, before), (0, peak), (1, after) peaks, in [-0.5, 0.5]: the
// sub-pixel saddle point along one axis. It starts the full-resolution refinement a fraction of
// a pixel from the corner instead of up to a level pixel, which saves it an iteration.
double peak_offset(float before, float peak, float after) {
  const double curvature = static_cast<double>(before) - 2.0 * peak + after;
  if (!(curvature < 0)) return 0;  // a plateau
  return std::clamp(0.5 * (before - after) / curvature, -0.5, 0.5);
}

}  // namespace

std::vector<SaddleCandidate> find_saddle_candidates(const GrayImageView& smoothed,
                                                    double min_contrast, double ring_radius_px,
                                                    int max_candidates) {
  std::vector<SaddleCandidate> candidates;
  struct Maximum {
    int x, y;
    float response;
    float left, right, above, below;  // the neighbours' responses, for the sub-pixel peak
  };
  std::vector<Maximum> maxima;
  const int border = std::max(kStep + 1, static_cast<int>(std::ceil(ring_radius_px)) + 1);
  const int width = smoothed.width, height = smoothed.height;
  if (width <= 2 * border + 2 || height <= 2 * border + 2) return candidates;

  // A sharp X-junction of contrast C gives 4R = 4C^2; blur lowers it. Demanding a quarter of
  // the sharp response at the minimum contrast keeps blurred corners and drops most texture.
  const float threshold = static_cast<float>(min_contrast * min_contrast);

  // Rolling rows (three each) of responses and of their horizontal 3-maxima: a pixel is a
  // local maximum when it equals the maximum of the three 3-maxima above, at and below it.
  // Every step is a branch-free loop the compiler vectorises; only the sparse flags are
  // scanned with branches.
  const std::size_t w = static_cast<std::size_t>(width);
  std::vector<float> rows(3 * w, 0), row_maxima(3 * w, 0);
  std::vector<std::uint8_t> flags(w + 8, 0);
  auto response_of = [&](int y) { return rows.data() + (y % 3) * w; };
  auto maxima_of = [&](int y) { return row_maxima.data() + (y % 3) * w; };
  auto compute_row = [&](int y) {
    float* r = response_of(y);
    saddle_response_row(smoothed, y, r);
    row_maxima_of(r, border - 1, width - border, maxima_of(y));
  };
  compute_row(border - 1);
  compute_row(border);
  for (int y = border; y < height - border; ++y) {
    compute_row(y + 1);
    const float* here = response_of(y);
    flag_maxima(here, maxima_of(y - 1), maxima_of(y), maxima_of(y + 1), threshold, border,
                width - border, flags.data());
    int last_x = -2;
    for (int x = border; x < width - border; x += 8) {
      // Eight flags at a time (flags past the row's end stay 0), one set bit per maximum.
      std::uint64_t block;
      std::memcpy(&block, flags.data() + x, sizeof block);
      for (; block != 0; block &= block - 1) {
        const int k = x + std::countr_zero(block) / 8;
        // One pixel per plateau: skip a maximum right next to the previous one.
        if (k == last_x + 1) continue;
        maxima.push_back({k, y, here[k], here[k - 1], here[k + 1], response_of(y - 1)[k],
                          response_of(y + 1)[k]});
        last_x = k;
      }
    }
  }
  // The ring test costs far more than the response: in heavy texture only the strongest
  // maxima are tested.
  const std::size_t tested = static_cast<std::size_t>(kTestedPerCandidate) * max_candidates;
  if (maxima.size() > tested) {
    std::nth_element(maxima.begin(), maxima.begin() + tested, maxima.end(),
                     [](const Maximum& a, const Maximum& b) { return a.response > b.response; });
    maxima.resize(tested);
  }
  const IntegerRing ring(ring_radius_px, smoothed.stride_bytes);
  for (const Maximum& m : maxima) {
    if (auto junction = ring.classify(smoothed.row(m.y) + m.x, min_contrast)) {
      const Eigen::Vector2d offset(peak_offset(m.left, m.response, m.right),
                                   peak_offset(m.above, m.response, m.below));
      candidates.push_back({Eigen::Vector2d(m.x, m.y) + offset, *junction});
    }
  }
  std::sort(candidates.begin(), candidates.end(),
            [](const SaddleCandidate& a, const SaddleCandidate& b) {
              return a.junction.contrast > b.junction.contrast;
            });
  if (static_cast<int>(candidates.size()) > max_candidates) candidates.resize(max_candidates);
  return candidates;
}

}  // namespace waymark::internal
