#include <waymark/markers/internal/hamming_index.h>

#include <bit>
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include <waymark/markers/test_rng_test.h>

namespace waymark::internal {
namespace {

std::optional<HammingIndex::Nearest> brute_force(const std::vector<std::uint64_t>& codes,
                                                 std::uint64_t code, int radius) {
  std::optional<HammingIndex::Nearest> best;
  for (std::uint32_t e = 0; e < codes.size(); ++e) {
    const int d = std::popcount(code ^ codes[e]);
    if (d <= radius && (!best || d < best->distance)) best = HammingIndex::Nearest{e, d};
  }
  return best;
}

// Queries near the codes and at random, within the planned radius (multi-indexed), beyond it
// (scanned) and of radius 0, against a scan of every code.
TEST(HammingIndex, FindsWhatAScanFindsAtEveryRadius) {
  auto rng = testing::test_rng();
  for (const int bits : {16, 36, 52}) {
    for (const int planned : {0, 2, 5}) {
      SCOPED_TRACE(std::to_string(bits) + " bits, planned radius " + std::to_string(planned));
      const std::uint64_t mask = bits == 64 ? ~0ull : (std::uint64_t{1} << bits) - 1;
      std::vector<std::uint64_t> codes(3000);
      for (std::uint64_t& c : codes) c = rng() & mask;
      const HammingIndex index(codes, bits, planned);
      for (int q = 0; q < 400; ++q) {
        std::uint64_t query = rng() & mask;
        if (q % 2 == 0) {
          query = codes[rng() % codes.size()];
          for (int flips = static_cast<int>(rng() % 8); flips > 0; --flips) {
            query ^= std::uint64_t{1} << (rng() % static_cast<std::uint64_t>(bits));
          }
        }
        for (const int radius : {0, planned, planned + 3}) {
          const auto expected = brute_force(codes, query, radius);
          const auto found = index.nearest(query, radius);
          ASSERT_EQ(found.has_value(), expected.has_value()) << radius;
          if (found) {
            EXPECT_EQ(found->distance, expected->distance) << radius;
          }
        }
      }
    }
  }
}

TEST(HammingIndex, AnswersNothingForANegativeRadius) {
  const HammingIndex index({0, 1, 3}, 8, 2);
  EXPECT_FALSE(index.nearest(0, -1));
  EXPECT_EQ(index.nearest(0, 0)->entry, 0u);
  EXPECT_EQ(index.nearest(7, 1)->entry, 2u);
}

}  // namespace
}  // namespace waymark::internal
