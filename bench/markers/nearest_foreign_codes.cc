#include "nearest_foreign_codes.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <limits>
#include <string>

#include <waymark/core/error.h>

namespace waymark::bench {

std::vector<NearestForeignCode> nearest_foreign_codes(const MarkerFamily& foreign,
                                                      const MarkerFamily& searched, int count) {
  if (foreign.grid_cells() != searched.grid_cells() ||
      foreign.border_offset_cells() != searched.border_offset_cells() ||
      foreign.border_side_cells() != searched.border_side_cells() ||
      foreign.border_polarity() != searched.border_polarity()) {
    throw InvalidArgument("nearest_foreign_codes: " + std::string(foreign.name()) + " and " +
                          std::string(searched.name()) +
                          " differ in printed grid or border, so one's cells do not read as the "
                          "other's");
  }
  std::vector<std::uint64_t> turned;
  for (const std::uint64_t code : searched.codes()) {
    for (int r = 0; r < 4; ++r) turned.push_back(searched.rotate(code, r));
  }
  std::vector<NearestForeignCode> codes;
  for (int id = 0; id < foreign.code_count(); ++id) {
    const std::uint64_t code = foreign.code(id);
    const std::uint64_t read =
        searched.read_code([&](MarkerCell cell) { return foreign.is_white(code, cell); });
    int bits = std::numeric_limits<int>::max();
    for (const std::uint64_t t : turned) bits = std::min(bits, std::popcount(read ^ t));
    codes.push_back({id, bits});
  }
  const auto nearer = [](const NearestForeignCode& a, const NearestForeignCode& b) {
    return a.bits != b.bits ? a.bits < b.bits : a.id < b.id;
  };
  const std::size_t kept = std::min(codes.size(), static_cast<std::size_t>(std::max(count, 0)));
  std::partial_sort(codes.begin(), codes.begin() + static_cast<std::ptrdiff_t>(kept), codes.end(),
                    nearer);
  codes.resize(kept);
  return codes;
}

}  // namespace waymark::bench
