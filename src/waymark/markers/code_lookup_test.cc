#include <waymark/markers/code_lookup.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <map>
#include <memory>
#include <numeric>
#include <random>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include <waymark/core/error.h>
#include <waymark/markers/family.h>
#include <waymark/markers/test_rng_test.h>

namespace waymark {
namespace {

// Scanned (<= 1024 codes) and multi-indexed families of every bit width.
const char* const kFamilies[] = {
    "aruco_4x4_50",   "aruco_5x5_100",  "aruco_6x6_250",  "aruco_7x7_1000",       "apriltag_36h11",
    "apriltag_36h10", "apriltag_41h12", "apriltag_52h13", "apriltag_circle49h12", "artag"};

// `code` with `count` distinct random bits of the low `bits` flipped.
std::uint64_t flip_bits(std::uint64_t code, int bits, int count, std::mt19937_64& rng) {
  std::vector<int> positions(static_cast<std::size_t>(bits));
  std::iota(positions.begin(), positions.end(), 0);
  std::shuffle(positions.begin(), positions.end(), rng);
  for (int i = 0; i < count; ++i)
    code ^= std::uint64_t{1} << positions[static_cast<std::size_t>(i)];
  return code;
}

// The reference: every id in every rotation, nearest first, ties to the smaller id then rotation.
std::optional<CodeMatch> brute_force(const std::vector<std::uint64_t>& turned, std::uint64_t code,
                                     int max_bits) {
  std::optional<CodeMatch> best;
  for (std::size_t e = 0; e < turned.size(); ++e) {
    const int distance = std::popcount(code ^ turned[e]);
    if (distance <= max_bits && (!best || distance < best->hamming)) {
      best = CodeMatch{static_cast<int>(e / 4), static_cast<int>(e % 4), distance};
    }
  }
  return best;
}

std::vector<std::uint64_t> all_turns(const MarkerFamily& family) {
  std::vector<std::uint64_t> turned;
  for (const std::uint64_t code : family.codes()) {
    for (int r = 0; r < 4; ++r) turned.push_back(family.rotate(code, r));
  }
  return turned;
}

// Building the index of the big families dominates these tests, so each (family, bound) is built
// once for the whole file; a lookup has no mutable state, so sharing it changes no result.
const CodeLookup& shared_lookup(const MarkerFamily& family, int max_bits) {
  static std::map<std::pair<std::string_view, int>, std::unique_ptr<CodeLookup>> lookups;
  std::unique_ptr<CodeLookup>& lookup = lookups[{family.name(), max_bits}];
  if (!lookup) lookup = std::make_unique<CodeLookup>(family, max_bits);
  return *lookup;
}

// No errors allowed, half the correctable ones and all of them: each builds a different index.
std::vector<int> bounds_to_try(const MarkerFamily& family) {
  std::vector<int> bounds = {0, family.max_correctable_bits() / 2, family.max_correctable_bits()};
  bounds.erase(std::unique(bounds.begin(), bounds.end()), bounds.end());
  return bounds;
}

TEST(CodeLookup, CorrectsUpToTheCorrectableBits) {
  auto rng = testing::test_rng();
  for (const char* name : kFamilies) {
    SCOPED_TRACE(name);
    const MarkerFamily& family = marker_family(name);
    const CodeLookup& lookup = shared_lookup(family, family.max_correctable_bits());
    std::uniform_int_distribution<int> pick_id(0, family.code_count() - 1);
    std::uniform_int_distribution<int> pick_turn(0, 3);
    for (int trial = 0; trial < 100; ++trial) {
      const int id = pick_id(rng);
      const int turn = pick_turn(rng);
      const int errors = trial % (lookup.max_bits() + 1);
      const std::uint64_t sampled =
          flip_bits(family.rotate(family.code(id), turn), family.bit_count(), errors, rng);
      const std::optional<CodeMatch> match = lookup.find(sampled);
      ASSERT_TRUE(match.has_value()) << "id " << id << " turn " << turn << " errors " << errors;
      EXPECT_EQ(match->id, id);
      EXPECT_EQ(match->rotation, turn);
      EXPECT_EQ(match->hamming, errors);
    }
  }
}

// With t = max_bits, a code k > t flips away from id i is more than t from i, and at least
// min_hamming - k from any other id; while k < min_hamming - t nothing lies within t, so the
// lookup must reject it rather than return a wrong id.
TEST(CodeLookup, RejectsCodesBeyondTheBound) {
  auto rng = testing::test_rng();
  for (const char* name : kFamilies) {
    SCOPED_TRACE(name);
    const MarkerFamily& family = marker_family(name);
    std::uniform_int_distribution<int> pick_id(0, family.code_count() - 1);
    for (const int t : bounds_to_try(family)) {
      const CodeLookup& lookup = shared_lookup(family, t);
      for (int errors = t + 1; errors < family.min_hamming() - t; ++errors) {
        for (int trial = 0; trial < 8; ++trial) {
          const int id = pick_id(rng);
          const std::uint64_t sampled =
              flip_bits(family.rotate(family.code(id), trial % 4), family.bit_count(), errors, rng);
          EXPECT_FALSE(lookup.find(sampled).has_value())
              << "id " << id << " errors " << errors << " max_bits " << t;
        }
      }
    }
  }
}

// Against the reference on codes near real ones (up to a few bits beyond the bound, where wrong
// ids may or may not lie within t) and on random codes: same id, rotation and distance.
TEST(CodeLookup, AgreesWithBruteForce) {
  auto rng = testing::test_rng();
  for (const char* name : kFamilies) {
    SCOPED_TRACE(name);
    const MarkerFamily& family = marker_family(name);
    const std::vector<std::uint64_t> turned = all_turns(family);
    for (const int max_bits : bounds_to_try(family)) {
      const CodeLookup& lookup = shared_lookup(family, max_bits);
      std::uniform_int_distribution<std::size_t> pick(0, turned.size() - 1);
      const std::uint64_t mask = (std::uint64_t{1} << family.bit_count()) - 1;
      for (int trial = 0; trial < 16; ++trial) {
        const std::uint64_t sampled =
            trial % 4 == 3 ? rng() & mask
                           : flip_bits(turned[pick(rng)], family.bit_count(),
                                       trial % (family.max_correctable_bits() + 4), rng);
        const std::optional<CodeMatch> expected = brute_force(turned, sampled, max_bits);
        const std::optional<CodeMatch> found = lookup.find(sampled);
        ASSERT_EQ(found.has_value(), expected.has_value()) << "max_bits " << max_bits;
        if (!found) continue;
        EXPECT_EQ(found->id, expected->id);
        EXPECT_EQ(found->rotation, expected->rotation);
        EXPECT_EQ(found->hamming, expected->hamming);
      }
    }
  }
}

TEST(CodeLookup, DefaultsToTheCorrectableBits) {
  EXPECT_EQ(CodeLookup(marker_family("apriltag_36h11")).max_bits(), 5);
  EXPECT_EQ(CodeLookup(marker_family("aruco_4x4_50")).max_bits(), 1);
}

TEST(CodeLookup, FewerBitsThanCorrectableRejectMore) {
  auto rng = testing::test_rng();
  const MarkerFamily& family = marker_family("apriltag_52h13");
  const CodeLookup lookup(family, 2);
  const std::uint64_t code = family.code(1234);
  EXPECT_EQ(lookup.find(flip_bits(code, 52, 2, rng))->id, 1234);
  EXPECT_FALSE(lookup.find(flip_bits(code, 52, 3, rng)).has_value());
}

TEST(CodeLookup, ExactLookupOfASymmetricCodePrefersRotationZero) {
  // aruco_original id 1023 (every row 01110) equals its own half turn (dictionaries README).
  const MarkerFamily& family = marker_family("aruco_original");
  const CodeLookup lookup(family);
  ASSERT_EQ(lookup.max_bits(), 0);
  const std::optional<CodeMatch> match = lookup.find(0x0e739ce);
  ASSERT_TRUE(match.has_value());
  EXPECT_EQ(match->id, 1023);
  EXPECT_EQ(match->rotation, 0);
}

TEST(CodeLookup, RejectsBadArguments) {
  const MarkerFamily& family = marker_family("apriltag_36h11");
  EXPECT_THROW(CodeLookup(family, 6), InvalidArgument);
  EXPECT_THROW(CodeLookup(family, -2), InvalidArgument);
  const CodeLookup lookup(family, 5);
  EXPECT_THROW(lookup.find(std::uint64_t{1} << 36), InvalidArgument);
}

TEST(CodeLookup, CornersFollowTheRotation) {
  const std::array<int, 4> quad = {10, 11, 12, 13};  // as sampled: TL, TR, BR, BL on screen
  EXPECT_EQ(marker_corners_from_quad(quad, 0), (std::array<int, 4>{10, 11, 12, 13}));
  // Turned once counter-clockwise, the marker's top-left corner is seen at the bottom-left.
  EXPECT_EQ(marker_corners_from_quad(quad, 1), (std::array<int, 4>{13, 10, 11, 12}));
  EXPECT_EQ(marker_corners_from_quad(quad, 2), (std::array<int, 4>{12, 13, 10, 11}));
  EXPECT_EQ(marker_corners_from_quad(quad, 3), (std::array<int, 4>{11, 12, 13, 10}));
}

}  // namespace
}  // namespace waymark
