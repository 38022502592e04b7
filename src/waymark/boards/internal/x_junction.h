#pragma once
// Tells a checkerboard X-junction (four quadrants, opposite ones of the same colour) from an
// L-corner, an edge, a line or a blob, by sampling a ring around the point (in the spirit of
// the ChESS detector, Bennett & Lasenby, "ChESS - Quick and robust detection of chess-board
// features", CVIU 2014). A straight line through an X-junction stays in two opposite, equally
// coloured quadrants, so the ring changes colour exactly four times and repeats after half a
// turn, however the board is rotated or foreshortened; an L-corner or an edge changes colour
// only twice, and a thin line crossing the centre has the line's colour at the centre instead
// of the mid grey of a saddle point.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>

#include <Eigen/Core>

#include <waymark/core/image_view.h>

namespace waymark::internal {

struct XJunction {
  // Mean of the bright ring samples minus mean of the dark ones, grey levels.
  double contrast = 0;
  // Unit vector (cos 2t, sin 2t), t = direction of the bright diagonal. Grid neighbours of a
  // checkerboard corner have their bright diagonal turned by about 90 deg, so their polarities
  // point roughly opposite (negative dot product); diagonal neighbours agree.
  Eigen::Vector2d polarity = Eigen::Vector2d::Zero();
};

constexpr int kRingSamples = 16;
// Grey levels on the ring, counter-clockwise on screen from the +x direction.
using RingSamples = std::array<double, kRingSamples>;

// The X-junction test on a ring already sampled; `centre_grey` is the grey at the centre.
std::optional<XJunction> classify_ring(const RingSamples& samples, double centre_grey,
                                       double min_contrast);

// The ring of one radius at integer pixel centres, its bilinear taps computed once: the candidate
// search tests hundreds of maxima per level, all at integer positions and at the same radius.
class IntegerRing {
 public:
  // For images whose rows are `stride_bytes` apart.
  IntegerRing(double radius_px, std::ptrdiff_t stride_bytes);
  // classify_ring on the ring around pixel `centre`, which must lie at least radius + 1 pixels
  // inside the image: the same answer, but the transition count that rejects most candidates
  // is taken on the integer samples, before any floating point.
  std::optional<XJunction> classify(const std::uint8_t* centre, double min_contrast) const;

 private:
  // Sixteen 16-bit lanes, one per tap (GCC/Clang vector extension): a tap's weighted sum is at
  // most 255 * kWeightOne, so every lane's arithmetic stays exact.
  typedef std::uint16_t Lanes __attribute__((vector_size(2 * kRingSamples)));
  static constexpr int kWeightOne = 256;
  // Offsets of the top-left and the bottom-left pixel of each tap's 2x2 neighbourhood from the
  // centre.
  std::array<std::ptrdiff_t, kRingSamples> top_offsets_, bottom_offsets_;
  // Bilinear weights of the four pixels (top-left, top-right, bottom-left, bottom-right), summing
  // to kWeightOne in every lane.
  Lanes w00_, w01_, w10_, w11_;
};

// Samples 16 points on a circle of `radius_px` around `centre`; nullopt unless they form an
// X-junction whose contrast is at least `min_contrast` grey levels (or the ring leaves the image).
std::optional<XJunction> classify_x_junction(const GrayImageView& image,
                                             const Eigen::Vector2d& centre, double radius_px,
                                             double min_contrast);

// The same tests without the centre's grey, for a point placed by other evidence (a ChArUco
// corner predicted from its markers and refined): a printed board's black squares need not meet
// at a point. On OpenCV's choriginal.jpg 12 of the 24 junctions have their squares' corners 1 to
// 3 px apart with paper between, and their centre 0.36 to 0.51 of the contrast off the mid grey,
// where the thin-line test allows kMaxCentreOffset (0.3). The ring's four transitions, its
// half-turn symmetry and its contrast still refuse an occluded or out-of-board corner.
std::optional<XJunction> classify_x_junction_ring(const GrayImageView& image,
                                                  const Eigen::Vector2d& centre, double radius_px,
                                                  double min_contrast);

// The same ring's contrast (bright mean minus dark mean, grey levels) without the shape tests;
// 0 when the ring leaves the image.
double ring_contrast(const GrayImageView& image, const Eigen::Vector2d& centre, double radius_px);

}  // namespace waymark::internal
