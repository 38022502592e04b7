#include <waymark/markers/internal/turned_codes.h>

namespace waymark::internal {

std::vector<std::uint64_t> turned_codes(const MarkerFamily& family) {
  // A turn permutes bits, so it distributes over OR: turning each byte of a code through a table
  // of 256 turned byte values is a few lookups instead of one step per bit, which keeps turning
  // the 65535 codes of apriltag_circle49h12 fast.
  const int bytes = (family.bit_count() + 7) / 8;
  std::vector<std::uint64_t> turned_bytes(static_cast<std::size_t>(3 * bytes * 256));
  const auto slot = [&](int r, int b, std::uint64_t v) {
    return static_cast<std::size_t>(((r - 1) * bytes + b) * 256) + static_cast<std::size_t>(v);
  };
  for (int r = 1; r < 4; ++r) {
    for (int b = 0; b < bytes; ++b) {
      // rotate() reads only the family's bits, so the top byte's spare bits do not matter.
      for (std::uint64_t v = 0; v < 256; ++v)
        turned_bytes[slot(r, b, v)] = family.rotate(v << (8 * b), r);
    }
  }
  std::vector<std::uint64_t> turned;
  turned.reserve(family.codes().size() * 4);
  for (const std::uint64_t code : family.codes()) {
    turned.push_back(code);
    for (int r = 1; r < 4; ++r) {
      std::uint64_t rotated = 0;
      for (int b = 0; b < bytes; ++b) rotated |= turned_bytes[slot(r, b, (code >> (8 * b)) & 0xff)];
      turned.push_back(rotated);
    }
  }
  return turned;
}

}  // namespace waymark::internal
