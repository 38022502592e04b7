#include <waymark/boards/internal/x_junction.h>

#include <array>
#include <cmath>
#include <numbers>

#include <waymark/core/bilinear.h>

namespace waymark::internal {
namespace {

constexpr double kMaxCentreOffset = 0.3;  // fraction of the contrast

struct RingDirections {
  std::array<double, kRingSamples> cos1, sin1, cos2, sin2;
  RingDirections() {
    for (int k = 0; k < kRingSamples; ++k) {
      const double phi = 2 * std::numbers::pi * k / kRingSamples;
      cos1[k] = std::cos(phi);
      sin1[k] = std::sin(phi);
      cos2[k] = std::cos(2 * phi);
      sin2[k] = std::sin(2 * phi);
    }
  }
};

const RingDirections& ring_directions() {
  static const RingDirections directions;
  return directions;
}

// The ring's samples, or false when it leaves the image.
bool sample_ring(const GrayImageView& image, const Eigen::Vector2d& centre, double radius_px,
                 RingSamples* samples) {
  if (!inside_for_bilinear(image, centre.x() - radius_px, centre.y() - radius_px) ||
      !inside_for_bilinear(image, centre.x() + radius_px, centre.y() + radius_px)) {
    return false;
  }
  const RingDirections& dir = ring_directions();
  for (int k = 0; k < kRingSamples; ++k) {
    (*samples)[k] = sample_bilinear(image, centre.x() + radius_px * dir.cos1[k],
                                    centre.y() + radius_px * dir.sin1[k]);
  }
  return true;
}

double ring_mean(const RingSamples& samples) {
  double sum = 0;
  for (const double s : samples) sum += s;
  return sum / kRingSamples;
}

}  // namespace

IntegerRing::IntegerRing(double radius_px, std::ptrdiff_t stride_bytes)
    : stride_bytes_(stride_bytes) {
  const RingDirections& dir = ring_directions();
  for (int k = 0; k < kRingSamples; ++k) {
    const double x = radius_px * dir.cos1[k], y = radius_px * dir.sin1[k];
    const double x0 = std::floor(x), y0 = std::floor(y);
    const double fx = x - x0, fy = y - y0;
    // Weights in 1/256ths: integer sums, one conversion per sample; the largest rounding error
    // is under a grey level.
    auto fixed = [](double weight) { return static_cast<int>(std::lround(weight * kWeightOne)); };
    Tap& tap = taps_[k];
    tap.offset = static_cast<std::ptrdiff_t>(y0) * stride_bytes + static_cast<std::ptrdiff_t>(x0);
    tap.w01 = fixed(fx * (1 - fy));
    tap.w10 = fixed((1 - fx) * fy);
    tap.w11 = fixed(fx * fy);
    tap.w00 = kWeightOne - tap.w01 - tap.w10 - tap.w11;
  }
}

void IntegerRing::sample(const std::uint8_t* centre, RingSamples* samples) const {
  for (int k = 0; k < kRingSamples; ++k) {
    const Tap& tap = taps_[k];
    const std::uint8_t* p = centre + tap.offset;
    const int sum = tap.w00 * p[0] + tap.w01 * p[1] + tap.w10 * p[stride_bytes_] +
                    tap.w11 * p[stride_bytes_ + 1];
    (*samples)[k] = sum * (1.0 / kWeightOne);
  }
}

double ring_contrast(const GrayImageView& image, const Eigen::Vector2d& centre, double radius_px) {
  RingSamples samples;
  if (!sample_ring(image, centre, radius_px, &samples)) return 0;
  const double mean = ring_mean(samples);
  double bright_sum = 0, dark_sum = 0;
  int bright_count = 0;
  for (const double s : samples) {
    if (s > mean) {
      bright_sum += s;
      ++bright_count;
    } else {
      dark_sum += s;
    }
  }
  if (bright_count == 0 || bright_count == kRingSamples) return 0;
  return bright_sum / bright_count - dark_sum / (kRingSamples - bright_count);
}

std::optional<XJunction> classify_ring(const RingSamples& samples, double centre_grey,
                                       double min_contrast) {
  const RingDirections& dir = ring_directions();
  const double mean = ring_mean(samples);
  int transitions = 0;
  for (int k = 0; k < kRingSamples; ++k) {
    transitions += (samples[k] > mean) != (samples[(k + 1) % kRingSamples] > mean);
  }
  if (transitions != 4) return std::nullopt;

  double bright_sum = 0, dark_sum = 0;
  int bright_count = 0;
  Eigen::Vector2d first_harmonic = Eigen::Vector2d::Zero();
  Eigen::Vector2d harmonic = Eigen::Vector2d::Zero();
  for (int k = 0; k < kRingSamples; ++k) {
    if (samples[k] > mean) {
      bright_sum += samples[k];
      ++bright_count;
    } else {
      dark_sum += samples[k];
    }
    first_harmonic += samples[k] * Eigen::Vector2d(dir.cos1[k], dir.sin1[k]);
    harmonic += (samples[k] - mean) * Eigen::Vector2d(dir.cos2[k], dir.sin2[k]);
  }
  // Opposite quadrants match, so the ring repeats after half a turn: its first harmonic (an
  // edge's signature, or a junction seen far off-centre) must stay below its second.
  if (!(first_harmonic.norm() < harmonic.norm())) return std::nullopt;
  XJunction junction;
  junction.contrast = bright_sum / bright_count - dark_sum / (kRingSamples - bright_count);
  if (junction.contrast < min_contrast) return std::nullopt;
  // The saddle point lies halfway between the colours; a thin line through the centre also
  // gives four transitions but has its own colour there.
  if (std::abs(centre_grey - mean) > kMaxCentreOffset * junction.contrast) return std::nullopt;
  junction.polarity = harmonic.normalized();
  return junction;
}

std::optional<XJunction> classify_x_junction(const GrayImageView& image,
                                             const Eigen::Vector2d& centre, double radius_px,
                                             double min_contrast) {
  RingSamples samples;
  if (!sample_ring(image, centre, radius_px, &samples)) return std::nullopt;
  return classify_ring(samples, sample_bilinear(image, centre.x(), centre.y()), min_contrast);
}

}  // namespace waymark::internal
