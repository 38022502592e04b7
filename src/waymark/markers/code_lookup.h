#pragma once
// Finds which marker (id) and which in-plane rotation a sampled code belongs to, correcting up to
// a chosen number of bit errors.
//
// A detector samples a quad's cells assuming its first corner is the marker's top-left (corners
// clockwise on screen: TL, TR, BR, BL) and reads the bits in the family's canonical order
// (MarkerFamily::read_code). If the marker appears turned by r quarter turns counter-clockwise,
// the sampled code is family.rotate(family.code(id), r); the lookup returns that id and r.
//
// Speed: every code is stored in its four rotations and found by multi-index hashing (the
// index lives in markers/internal/, behind a pointer, so this header needs none of it).

#include <array>
#include <cstdint>
#include <memory>
#include <optional>

#include <waymark/markers/family.h>

namespace waymark {

namespace internal {
class HammingIndex;
}

struct CodeMatch {
  int id = 0;
  // Quarter turns counter-clockwise of the marker as seen: sampled = family.rotate(code(id),
  // rotation), 0..3.
  int rotation = 0;
  // Bits that differ between the sampled code and the matched one (<= max_bits).
  int hamming = 0;
};

class CodeLookup {
 public:
  // Use the family's max_correctable_bits().
  static constexpr int kCorrectable = -1;

  // `max_bits`: the most bit errors a match may have. Up to the family's max_correctable_bits()
  // ((min_hamming - 1) / 2); fewer lowers false positives on random quads at the cost of
  // rejecting worn or blurred markers. Throws InvalidArgument when it is negative (other than
  // kCorrectable) or above max_correctable_bits(). The family must outlive the lookup.
  // Building indexes every code in four rotations (for apriltag_circle49h12: 262140 entries, a few
  // MiB, some tens of milliseconds), so build one per family and bound and reuse it; find() is
  // const and safe to call from several threads.
  explicit CodeLookup(const MarkerFamily& family, int max_bits = kCorrectable);
  ~CodeLookup();
  CodeLookup(CodeLookup&&) noexcept;
  CodeLookup& operator=(CodeLookup&&) noexcept;

  // The (id, rotation) whose code is nearest to `sampled_code`, if it lies within max_bits().
  // Within max_correctable_bits() the nearest one is unique. Only for a family with min_hamming 0
  // (aruco_original, id 1023 equals its own half turn) can several match exactly; then the
  // smallest id and rotation win. Throws InvalidArgument if `sampled_code` has bits above
  // bit_count().
  std::optional<CodeMatch> find(std::uint64_t sampled_code) const;

  int max_bits() const { return max_bits_; }
  const MarkerFamily& family() const { return *family_; }

 private:
  const MarkerFamily* family_;
  int max_bits_;
  // Entry e is code id e / 4 turned by e % 4 quarter turns. Allocated once by the constructor;
  // find() pays one indirection, no allocation.
  std::unique_ptr<const internal::HammingIndex> index_;
};

// The quad's corners (clockwise on screen, the first assumed top-left when sampling) reordered to
// the marker's own top-left, top-right, bottom-right, bottom-left as printed, given the matched
// rotation: marker corner k is quad corner (k + 4 - rotation) % 4.
template <typename Point>
std::array<Point, 4> marker_corners_from_quad(const std::array<Point, 4>& quad, int rotation) {
  const int r = ((rotation % 4) + 4) % 4;
  std::array<Point, 4> corners;
  for (int k = 0; k < 4; ++k) corners[k] = quad[(k + 4 - r) % 4];
  return corners;
}

}  // namespace waymark
