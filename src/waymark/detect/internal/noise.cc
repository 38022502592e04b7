#include <waymark/detect/internal/noise.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <numbers>

namespace waymark::internal {
namespace {

constexpr int kStridePx = 8;
// |response| reaches 8 * 255; beyond this many grey levels a sample is an edge, not noise.
constexpr int kMaxResponse = 1024;
// Lower quartile of |x| for a zero-mean normal x, in units of its standard deviation.
constexpr double kQuartileOfAbsNormal = 0.3186;
// Standard deviation of the 3x3 second difference on unit white noise: sqrt(1+4+1+4+16+4+1+4+1).
constexpr double kResponseGain = 6.0;
// Fractions of min_contrast_grey: where smoothing starts, and the noise it aims at (noise.h).
constexpr double kNoisyFraction = 0.2;
constexpr double kQuietFraction = 0.125;
constexpr double kMaxSigmaPx = 3.0;

}  // namespace

double estimate_noise_grey(const cv::Mat& gray) {
  if (gray.cols < 3 || gray.rows < 3) return 0;
  std::array<int, kMaxResponse + 1> histogram{};
  int samples = 0;
  for (int y = 1; y + 1 < gray.rows; y += kStridePx) {
    const std::uint8_t* up = gray.ptr<std::uint8_t>(y - 1);
    const std::uint8_t* mid = gray.ptr<std::uint8_t>(y);
    const std::uint8_t* down = gray.ptr<std::uint8_t>(y + 1);
    for (int x = 1; x + 1 < gray.cols; x += kStridePx) {
      const int corners = up[x - 1] + up[x + 1] + down[x - 1] + down[x + 1];
      const int sides = up[x] + down[x] + mid[x - 1] + mid[x + 1];
      const int response = std::abs(corners - 2 * sides + 4 * mid[x]);
      ++histogram[static_cast<std::size_t>(std::min(response, kMaxResponse))];
      ++samples;
    }
  }
  // The lower quartile, interpolated within its bin so that low noise does not snap to 0 or 1.
  const double rank = 0.25 * samples;
  int below = 0;
  for (int v = 0; v <= kMaxResponse; ++v) {
    const int count = histogram[static_cast<std::size_t>(v)];
    if (below + count >= rank) {
      const double quartile = v - 0.5 + (rank - below) / std::max(count, 1);
      return std::max(0.0, quartile) / (kQuartileOfAbsNormal * kResponseGain);
    }
    below += count;
  }
  return kMaxResponse / (kQuartileOfAbsNormal * kResponseGain);
}

double search_smoothing_sigma_px(double noise_grey, int min_contrast_grey) {
  if (noise_grey <= kNoisyFraction * min_contrast_grey) return 0;
  const double sigma_px =
      noise_grey / (2 * std::sqrt(std::numbers::pi) * kQuietFraction * min_contrast_grey);
  return std::min(kMaxSigmaPx, sigma_px);
}

}  // namespace waymark::internal
