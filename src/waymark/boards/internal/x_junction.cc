#include <waymark/boards/internal/x_junction.h>

#include <array>
#include <cmath>
#include <numbers>

#include <waymark/boards/internal/bilinear.h>

namespace waymark::internal {
namespace {

constexpr int kRingSamples = 16;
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
                 std::array<double, kRingSamples>* samples, double* mean) {
  if (!inside_for_bilinear(image, centre.x() - radius_px, centre.y() - radius_px) ||
      !inside_for_bilinear(image, centre.x() + radius_px, centre.y() + radius_px)) {
    return false;
  }
  const RingDirections& dir = ring_directions();
  *mean = 0;
  for (int k = 0; k < kRingSamples; ++k) {
    (*samples)[k] = sample_bilinear(image, centre.x() + radius_px * dir.cos1[k],
                                    centre.y() + radius_px * dir.sin1[k]);
    *mean += (*samples)[k];
  }
  *mean /= kRingSamples;
  return true;
}

}  // namespace

double ring_contrast(const GrayImageView& image, const Eigen::Vector2d& centre, double radius_px) {
  std::array<double, kRingSamples> samples;
  double mean = 0;
  if (!sample_ring(image, centre, radius_px, &samples, &mean)) return 0;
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

std::optional<XJunction> classify_x_junction(const GrayImageView& image,
                                             const Eigen::Vector2d& centre, double radius_px,
                                             double min_contrast) {
  std::array<double, kRingSamples> samples;
  double mean = 0;
  if (!sample_ring(image, centre, radius_px, &samples, &mean)) return std::nullopt;
  const RingDirections& dir = ring_directions();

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
  const double centre_grey = sample_bilinear(image, centre.x(), centre.y());
  if (std::abs(centre_grey - mean) > kMaxCentreOffset * junction.contrast) return std::nullopt;
  junction.polarity = harmonic.normalized();
  return junction;
}

}  // namespace waymark::internal
