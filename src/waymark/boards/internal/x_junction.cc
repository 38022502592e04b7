#include <waymark/boards/internal/x_junction.h>

#include <array>
#include <cmath>
#include <numbers>

#include <waymark/core/bilinear.h>
#include <waymark/core/simd_clones.h>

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

// The rest of classify_ring's test, on a ring that changes colour four times about its `mean`.
std::optional<XJunction> junction_of_ring(const RingSamples& samples, double mean,
                                          double centre_grey, double min_contrast) {
  // The harmonics sum samples times cos(n phi) and sin(n phi). Half a turn away the first
  // harmonic's factors change sign and a quarter turn away the second's, so the samples are
  // first combined: eight differences for the first, four for the second (whose factors sum
  // to zero, so the mean drops out).
  const RingDirections& dir = ring_directions();
  constexpr int kHalf = kRingSamples / 2, kQuarter = kRingSamples / 4;
  double first_x = 0, first_y = 0, second_x = 0, second_y = 0;
  for (int k = 0; k < kHalf; ++k) {
    const double opposite = samples[k] - samples[k + kHalf];
    first_x += opposite * dir.cos1[k];
    first_y += opposite * dir.sin1[k];
  }
  for (int k = 0; k < kQuarter; ++k) {
    const double alternating =
        samples[k] - samples[k + kQuarter] + samples[k + kHalf] - samples[k + kHalf + kQuarter];
    second_x += alternating * dir.cos2[k];
    second_y += alternating * dir.sin2[k];
  }
  const Eigen::Vector2d first_harmonic(first_x, first_y), harmonic(second_x, second_y);
  // Opposite quadrants match, so the ring repeats after half a turn: its first harmonic (an
  // edge's signature, or a junction seen far off-centre) must stay below its second.
  if (!(first_harmonic.norm() < harmonic.norm())) return std::nullopt;
  // Branch-free: whether a sample is bright is a coin toss to the branch predictor.
  double bright_sum = 0, dark_sum = 0;
  int bright_count = 0;
  for (const double s : samples) {
    const bool bright = s > mean;
    bright_sum += bright ? s : 0.0;
    dark_sum += bright ? 0.0 : s;
    bright_count += bright;
  }
  XJunction junction;
  junction.contrast = bright_sum / bright_count - dark_sum / (kRingSamples - bright_count);
  if (junction.contrast < min_contrast) return std::nullopt;
  // The saddle point lies halfway between the colours; a thin line through the centre also
  // gives four transitions but has its own colour there.
  if (std::abs(centre_grey - mean) > kMaxCentreOffset * junction.contrast) return std::nullopt;
  junction.polarity = harmonic.normalized();
  return junction;
}

}  // namespace

IntegerRing::IntegerRing(double radius_px, std::ptrdiff_t stride_bytes) {
  const RingDirections& dir = ring_directions();
  for (int k = 0; k < kRingSamples; ++k) {
    const double x = radius_px * dir.cos1[k], y = radius_px * dir.sin1[k];
    const double x0 = std::floor(x), y0 = std::floor(y);
    const double fx = x - x0, fy = y - y0;
    // Weights in 1/256ths: integer sums, one conversion per sample; the largest rounding error
    // is under a grey level.
    auto fixed = [](double weight) {
      return static_cast<std::uint16_t>(std::lround(weight * kWeightOne));
    };
    top_offsets_[k] =
        static_cast<std::ptrdiff_t>(y0) * stride_bytes + static_cast<std::ptrdiff_t>(x0);
    bottom_offsets_[k] = top_offsets_[k] + stride_bytes;
    w01_[k] = fixed(fx * (1 - fy));
    w10_[k] = fixed((1 - fx) * fy);
    w11_[k] = fixed(fx * fy);
    w00_[k] = static_cast<std::uint16_t>(kWeightOne - w01_[k] - w10_[k] - w11_[k]);
  }
}

WAYMARK_SIMD_CLONES std::optional<XJunction> IntegerRing::classify(const std::uint8_t* centre,
                                                                   double min_contrast) const {
  // Each tap's top and bottom pixel pairs, two grey levels to a lane (low byte the left one);
  // then all sixteen bilinear sums at once.
  Lanes top, bottom;
  for (int k = 0; k < kRingSamples; ++k) {
    const std::uint8_t* p = centre + top_offsets_[k];
    const std::uint8_t* q = centre + bottom_offsets_[k];
    top[k] = static_cast<std::uint16_t>(p[0] | p[1] << 8);
    bottom[k] = static_cast<std::uint16_t>(q[0] | q[1] << 8);
  }
  const Lanes fixed = w00_ * (top & 0xff) + w01_ * (top >> 8) + w10_ * (bottom & 0xff) +
                      w11_ * (bottom >> 8);  // grey levels in 1/kWeightOne
  int total = 0;
  for (int k = 0; k < kRingSamples; ++k) total += fixed[k];
  // A sample is above the ring's mean when kRingSamples times it exceeds the total, i.e. when
  // it exceeds total / kRingSamples rounded down: exactly classify_ring's comparison, as the
  // samples and their mean are exact in double. Counted across the lanes: a lane differs from
  // the next (the last from the first) at each transition.
  // The mean spread over the lanes by hand: comparing with a scalar makes g++ promote it to int,
  // which the sanitizer build refuses as a truncating conversion to the lanes.
  const auto mean = static_cast<std::uint16_t>(total / kRingSamples);
  Lanes mean_lanes;
  for (int k = 0; k < kRingSamples; ++k) mean_lanes[k] = mean;
  const Lanes above = fixed > mean_lanes;
  Lanes changes = (above ^ __builtin_shufflevector(above, above, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11,
                                                   12, 13, 14, 15, 0)) &
                  1;
  changes += __builtin_shufflevector(changes, changes, 8, 9, 10, 11, 12, 13, 14, 15, 0, 1, 2, 3, 4,
                                     5, 6, 7);
  changes +=
      __builtin_shufflevector(changes, changes, 4, 5, 6, 7, 0, 1, 2, 3, 4, 5, 6, 7, 0, 1, 2, 3);
  changes +=
      __builtin_shufflevector(changes, changes, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3, 0, 1);
  const int transitions = changes[0] + changes[1];
  if (transitions != 4) return std::nullopt;
  RingSamples samples;
  for (int k = 0; k < kRingSamples; ++k) samples[k] = fixed[k] * (1.0 / kWeightOne);
  return junction_of_ring(samples, total * (1.0 / (kWeightOne * kRingSamples)), *centre,
                          min_contrast);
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
  const double mean = ring_mean(samples);
  int transitions = 0;
  for (int k = 0; k < kRingSamples; ++k) {
    transitions += (samples[k] > mean) != (samples[(k + 1) % kRingSamples] > mean);
  }
  if (transitions != 4) return std::nullopt;
  return junction_of_ring(samples, mean, centre_grey, min_contrast);
}

std::optional<XJunction> classify_x_junction(const GrayImageView& image,
                                             const Eigen::Vector2d& centre, double radius_px,
                                             double min_contrast) {
  RingSamples samples;
  if (!sample_ring(image, centre, radius_px, &samples)) return std::nullopt;
  return classify_ring(samples, sample_bilinear(image, centre.x(), centre.y()), min_contrast);
}

std::optional<XJunction> classify_x_junction_ring(const GrayImageView& image,
                                                  const Eigen::Vector2d& centre, double radius_px,
                                                  double min_contrast) {
  RingSamples samples;
  if (!sample_ring(image, centre, radius_px, &samples)) return std::nullopt;
  return classify_ring(samples, ring_mean(samples), min_contrast);
}

}  // namespace waymark::internal
