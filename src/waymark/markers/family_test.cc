#include <waymark/markers/family.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <waymark/core/error.h>
#include <waymark/markers/test_rng_test.h>

namespace waymark {
namespace {

struct KnownCode {
  int id;
  std::uint64_t code;
};

struct KnownFamily {
  const char* name;
  int code_count;
  int bit_count;
  int min_hamming;
  KnownCode codes[3];
};

// Typed from the dictionaries JSON (ncodes, nbits, min_hamming, codes of the first, middle and
// last id), not produced by the generator.
const KnownFamily kKnown[] = {
    {"aruco_4x4_50", 50, 16, 4, {{0, 0xb532}, {25, 0x9471}, {49, 0x5013}}},
    {"aruco_4x4_100", 100, 16, 3, {{0, 0xb532}, {50, 0x5194}, {99, 0x70c7}}},
    {"aruco_4x4_250", 250, 16, 3, {{0, 0xb532}, {125, 0x1306}, {249, 0x6d31}}},
    {"aruco_4x4_1000", 1000, 16, 2, {{0, 0xb532}, {500, 0x2ccf}, {999, 0xf7bf}}},
    {"aruco_5x5_50", 50, 25, 8, {{0, 0x145b2bc}, {25, 0x1a59972}, {49, 0x0f6b7d7}}},
    {"aruco_5x5_100", 100, 25, 7, {{0, 0x145b2bc}, {50, 0x11b58e4}, {99, 0x0448efd}}},
    {"aruco_5x5_250", 250, 25, 6, {{0, 0x145b2bc}, {125, 0x0a603e1}, {249, 0x01535bb}}},
    {"aruco_5x5_1000", 1000, 25, 5, {{0, 0x145b2bc}, {500, 0x14950d2}, {999, 0x1f7921d}}},
    {"aruco_6x6_50", 50, 36, 13, {{0, 0x1e3dd82a6}, {25, 0xc67549490}, {49, 0x93eb78b14}}},
    {"aruco_6x6_100", 100, 36, 12, {{0, 0x1e3dd82a6}, {50, 0x988da84d4}, {99, 0x5e6eef402}}},
    {"aruco_6x6_250", 250, 36, 11, {{0, 0x1e3dd82a6}, {125, 0xb537314b4}, {249, 0x703d38a60}}},
    {"aruco_6x6_1000", 1000, 36, 9, {{0, 0x1e3dd82a6}, {500, 0x416379f27}, {999, 0xfed63e1ff}}},
    {"aruco_7x7_50",
     50,
     49,
     19,
     {{0, 0x1bab8d94b9415}, {25, 0x128bbc45026b2}, {49, 0x0e555f24151c7}}},
    {"aruco_7x7_100",
     100,
     49,
     18,
     {{0, 0x1bab8d94b9415}, {50, 0x0f310ea770c6d}, {99, 0x173d438c9c4d6}}},
    {"aruco_7x7_250",
     250,
     49,
     17,
     {{0, 0x1bab8d94b9415}, {125, 0x008500a34df3e}, {249, 0x1de993a32b9e4}}},
    {"aruco_7x7_1000",
     1000,
     49,
     14,
     {{0, 0x1bab8d94b9415}, {500, 0x181d5714c09ca}, {999, 0x1cfcd2dc40d3f}}},
    {"aruco_original", 1024, 25, 0, {{0, 0x1084210}, {512, 0x0984210}, {1023, 0x0e739ce}}},
    {"aruco_mip_36h12", 250, 36, 12, {{0, 0xd2b63a09d}, {125, 0x365e78ef9}, {249, 0x4d58dbea0}}},
    {"apriltag_16h5", 30, 16, 5, {{0, 0x27c8}, {15, 0xb702}, {29, 0xb57a}}},
    {"apriltag_25h9", 35, 25, 9, {{0, 0x156f1f4}, {17, 0x09670ad}, {34, 0x0a64f8d}}},
    {"apriltag_36h10", 2320, 36, 10, {{0, 0x1a42f9469}, {1160, 0xe05f02f3c}, {2319, 0xd9f564f30}}},
    {"apriltag_36h11", 587, 36, 11, {{0, 0xd7e00984b}, {293, 0x81163df5a}, {586, 0xe8b772fe0}}},
    {"apriltag_41h12",
     2115,
     41,
     12,
     {{0, 0x1bd8a64ad10}, {1057, 0x14ac177b4a5}, {2114, 0x1ee40155a64}}},
    {"apriltag_52h13",
     48714,
     52,
     13,
     {{0, 0x4064a19651ff1}, {24357, 0xa3b34a804a9e2}, {48713, 0xcdc7a163acc66}}},
    {"apriltag_circle21h7", 38, 21, 7, {{0, 0x157863}, {19, 0x0762fb}, {37, 0x1ec1e3}}},
    {"apriltag_circle49h12",
     65535,
     49,
     12,
     {{0, 0x0c6c921d8614a}, {32767, 0x19ef6127e5793}, {65534, 0x1e520c2997b43}}},
    {"apriltag_custom48h12",
     42211,
     48,
     12,
     {{0, 0xd6c8ae76dff0}, {21105, 0x9fb616d26e63}, {42210, 0x18bccac8b0f5}}},
    {"artag", 1023, 36, 4, {{0, 0xf89c68ea2}, {511, 0xb9d9000de}, {1022, 0x98f57bd0c}}},
};

TEST(MarkerFamily, NamesListEveryFamilyInOrder) {
  const auto names = marker_family_names();
  ASSERT_EQ(names.size(), std::size(kKnown));
  for (std::size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(names[i], kKnown[i].name);
    EXPECT_EQ(marker_family(names[i]).name(), names[i]);
  }
}

TEST(MarkerFamily, TablesMatchTheDictionaries) {
  for (const KnownFamily& known : kKnown) {
    SCOPED_TRACE(known.name);
    const MarkerFamily& family = marker_family(known.name);
    EXPECT_EQ(family.code_count(), known.code_count);
    EXPECT_EQ(family.bit_count(), known.bit_count);
    EXPECT_EQ(family.min_hamming(), known.min_hamming);
    for (const KnownCode& code : known.codes) EXPECT_EQ(family.code(code.id), code.code);
    EXPECT_FALSE(family.source_file().empty());
    EXPECT_FALSE(family.provenance().empty());
  }
}

TEST(MarkerFamily, ArtagKeepsItsProvenanceNote) {
  const std::string provenance(marker_family("artag").provenance());
  EXPECT_NE(provenance.find("GPLv3"), std::string::npos);
  EXPECT_NE(provenance.find("BSD-2-Clause"), std::string::npos);
  EXPECT_NE(provenance.find("factual data"), std::string::npos);
}

// The exact rotation-aware minimum (dictionaries README: over pairs of ids and all four turns,
// and over each id and its own three turns) for the families of up to 1024 codes; for the big
// ones the minimum over a sample of ids against all others, which can only be larger.
TEST(MarkerFamily, MinHammingHoldsForTheCodes) {
  auto rng = testing::test_rng();
  for (const KnownFamily& known : kKnown) {
    SCOPED_TRACE(known.name);
    const MarkerFamily& family = marker_family(known.name);
    std::vector<std::uint64_t> turned;  // turned[4 * id + r]
    for (const std::uint64_t code : family.codes()) {
      for (int r = 0; r < 4; ++r) turned.push_back(family.rotate(code, r));
    }
    const bool exhaustive = family.code_count() <= 1024;
    std::vector<int> ids;
    if (exhaustive) {
      for (int id = 0; id < family.code_count(); ++id) ids.push_back(id);
    } else {
      std::uniform_int_distribution<int> pick(0, family.code_count() - 1);
      for (int i = 0; i < 8; ++i) ids.push_back(pick(rng));
    }
    int smallest = 64;
    for (const int i : ids) {
      const std::uint64_t a = family.code(i);
      for (int r = 1; r < 4; ++r)
        smallest = std::min(smallest, std::popcount(a ^ turned[4 * i + r]));
      for (int j = exhaustive ? i + 1 : 0; j < family.code_count(); ++j) {
        if (j == i) continue;
        for (int r = 0; r < 4; ++r)
          smallest = std::min(smallest, std::popcount(a ^ turned[4 * j + r]));
      }
    }
    if (exhaustive) {
      EXPECT_EQ(smallest, known.min_hamming);
    } else {
      EXPECT_GE(smallest, known.min_hamming);
    }
  }
}

TEST(MarkerFamily, CorrectableBitsAreHalfTheDistance) {
  EXPECT_EQ(marker_family("apriltag_36h11").max_correctable_bits(), 5);
  EXPECT_EQ(marker_family("apriltag_52h13").max_correctable_bits(), 6);
  EXPECT_EQ(marker_family("aruco_4x4_1000").max_correctable_bits(), 0);
  EXPECT_EQ(marker_family("aruco_original").max_correctable_bits(), 0);
}

// Ids x 4 rotations x the codes within `bits` of each, over all 2^bits codes, at most 1.
TEST(MarkerFamily, RandomMatchFractionCountsTheCodesWithinReach) {
  const MarkerFamily& small = marker_family("aruco_4x4_250");
  EXPECT_DOUBLE_EQ(small.random_match_fraction(0), 4.0 * 250 / 65536);
  EXPECT_DOUBLE_EQ(small.random_match_fraction(1), 4.0 * 250 * (1 + 16) / 65536);
  EXPECT_DOUBLE_EQ(small.random_match_fraction(2), 1.0);  // 2.09 by the union bound
  EXPECT_DOUBLE_EQ(marker_family("apriltag_16h5").random_match_fraction(2),
                   4.0 * 30 * (1 + 16 + 120) / 65536);
  // Erased bits match either way: 2^erased as many codes, the errors counted on the rest.
  EXPECT_DOUBLE_EQ(marker_family("aruco_4x4_50").random_match_fraction(0, 3), 4.0 * 50 * 8 / 65536);
  EXPECT_DOUBLE_EQ(marker_family("apriltag_36h11").random_match_fraction(4, 2),
                   4.0 * 587 * (1 + 34 + 561 + 5984 + 46376) / std::ldexp(1.0, 34));
  const double tag36 = marker_family("apriltag_36h11").random_match_fraction(5);
  EXPECT_DOUBLE_EQ(tag36, 4.0 * 587 * (1 + 36 + 630 + 7140 + 58905 + 376992) / std::ldexp(1.0, 36));
}

TEST(MarkerFamily, ClassicLayoutsDropTheWhiteRing) {
  const MarkerFamily& tag = marker_family("apriltag_36h11");
  EXPECT_EQ(tag.grid_cells(), 8);
  EXPECT_EQ(tag.border_offset_cells(), 0);
  EXPECT_EQ(tag.border_side_cells(), 8);
  EXPECT_EQ(tag.border_polarity(), BorderPolarity::kBlackInside);
  // JSON bit 0 is at bit coordinates (1, 1) of width_at_border 8: inside the 1-cell border.
  EXPECT_EQ(tag.bit_cell(0), (MarkerCell{1, 1}));
  EXPECT_EQ(tag.bit_cell(9), (MarkerCell{6, 1}));
  EXPECT_EQ(tag.cell_kind({0, 0}), MarkerCellKind::kBlack);
  EXPECT_EQ(tag.cell_kind({7, 4}), MarkerCellKind::kBlack);
  EXPECT_EQ(tag.cell_kind({3, 3}), MarkerCellKind::kData);

  const MarkerFamily& aruco = marker_family("aruco_6x6_250");
  EXPECT_EQ(aruco.grid_cells(), 8);
  EXPECT_EQ(aruco.border_side_cells(), 8);
  EXPECT_EQ(aruco.bit_cell(0), (MarkerCell{1, 1}));   // MSB: top-left data cell
  EXPECT_EQ(aruco.bit_cell(7), (MarkerCell{2, 2}));   // row-major: second row, second column
  EXPECT_EQ(aruco.bit_cell(35), (MarkerCell{6, 6}));  // LSB: bottom-right data cell
}

TEST(MarkerFamily, ReversedBordersKeepTheOuterDataRing) {
  const MarkerFamily& tag = marker_family("apriltag_41h12");
  EXPECT_EQ(tag.grid_cells(), 9);
  EXPECT_EQ(tag.border_offset_cells(), 2);
  EXPECT_EQ(tag.border_side_cells(), 5);
  EXPECT_EQ(tag.border_polarity(), BorderPolarity::kWhiteInside);
  // JSON bit 0 is (-2, -2) shifted by (9 - 5) / 2 = 2: the top-left cell.
  EXPECT_EQ(tag.bit_cell(0), (MarkerCell{0, 0}));
  EXPECT_EQ(tag.bit_cell(8), (MarkerCell{3, 3}));
  EXPECT_EQ(tag.cell_kind({1, 1}), MarkerCellKind::kBlack);  // ring 1: black
  EXPECT_EQ(tag.cell_kind({2, 4}), MarkerCellKind::kWhite);  // ring 2: white
  EXPECT_EQ(tag.cell_kind({4, 4}), MarkerCellKind::kData);   // centre

  const MarkerFamily& circle = marker_family("apriltag_circle49h12");
  EXPECT_EQ(circle.grid_cells(), 11);
  EXPECT_EQ(circle.border_offset_cells(), 3);
  EXPECT_EQ(circle.border_side_cells(), 5);
  // Outside the circle: printed black, all white in other prints of the same tag.
  EXPECT_EQ(circle.cell_kind({0, 0}), MarkerCellKind::kEither);
  EXPECT_FALSE(circle.is_white(circle.code(0), {0, 0}));
  EXPECT_EQ(circle.cell_kind({2, 2}), MarkerCellKind::kBlack);  // the ring around the border
  int either = 0;
  for (const ReferenceCell& r : circle.reference_cells()) {
    EXPECT_EQ(r.either, circle.cell_kind(r.cell) == MarkerCellKind::kEither);
    either += r.either ? 1 : 0;
  }
  EXPECT_EQ(either, 32);
  // Only the circles have such cells.
  for (const std::string_view name : marker_family_names()) {
    const MarkerFamily& family = marker_family(name);
    if (name.find("circle") != std::string_view::npos) continue;
    for (int y = 0; y < family.grid_cells(); ++y) {
      for (int x = 0; x < family.grid_cells(); ++x) {
        EXPECT_NE(family.cell_kind({x, y}), MarkerCellKind::kEither) << name;
      }
    }
  }

  EXPECT_EQ(marker_family("apriltag_52h13").grid_cells(), 10);
  EXPECT_EQ(marker_family("apriltag_custom48h12").grid_cells(), 10);
}

TEST(MarkerFamily, FourQuarterTurnsAreTheIdentity) {
  for (const std::string_view name : marker_family_names()) {
    const MarkerFamily& family = marker_family(name);
    for (int id = 0; id < std::min(family.code_count(), 20); ++id) {
      const std::uint64_t code = family.code(id);
      EXPECT_EQ(family.rotate(family.rotate(code, 3), 1), code) << name << " id " << id;
      EXPECT_EQ(family.rotate(code, 4), code);
      EXPECT_EQ(family.rotate(code, -1), family.rotate(code, 3));
      EXPECT_EQ(family.rotate(family.rotate(code, 1), 1), family.rotate(code, 2));
    }
  }
}

// The dictionaries README: AprilTag's rotate90 is a cyclic shift. For nbits = 4k, the code
// rotates left by k bits; for nbits = 4k + 1 the centre bit (the LSB) stays and the other 4k bits
// rotate left by k.
std::uint64_t apriltag_cyclic_shift(std::uint64_t code, int nbits) {
  const int fixed = nbits % 4 == 1 ? 1 : 0;
  const int ring = nbits - fixed;
  const std::uint64_t mask = (std::uint64_t{1} << ring) - 1;
  const std::uint64_t w = code >> fixed;
  const std::uint64_t shifted = ((w << (ring / 4)) | (w >> (ring - ring / 4))) & mask;
  return (shifted << fixed) | (code & fixed);
}

TEST(MarkerFamily, AprilTagTurnIsACyclicShift) {
  for (const std::string_view name : marker_family_names()) {
    if (!name.starts_with("apriltag_")) continue;
    const MarkerFamily& family = marker_family(name);
    for (int id = 0; id < family.code_count(); id += std::max(1, family.code_count() / 50)) {
      const std::uint64_t code = family.code(id);
      EXPECT_EQ(family.rotate(code, 1), apriltag_cyclic_shift(code, family.bit_count()))
          << name << " id " << id;
    }
  }
}

TEST(MarkerFamily, ReadCodeFollowsTheRenderingRule) {
  const MarkerFamily& family = marker_family("apriltag_25h9");
  const std::uint64_t code = family.code(17);
  EXPECT_EQ(family.read_code([&](MarkerCell cell) { return family.is_white(code, cell); }), code);
}

TEST(MarkerFamily, IdOutOfRangeNamesTheRange) {
  const MarkerFamily& family = marker_family("apriltag_36h11");
  EXPECT_TRUE(family.has_id(586));
  EXPECT_FALSE(family.has_id(587));
  try {
    family.code(587);
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& error) {
    EXPECT_NE(std::string(error.what()).find("587 ids (0..586)"), std::string::npos)
        << error.what();
  }
  EXPECT_THROW(family.code(-1), InvalidArgument);
  EXPECT_THROW(family.cell_kind({8, 0}), InvalidArgument);
}

TEST(MarkerFamily, UnknownNameListsTheKnownOnes) {
  try {
    marker_family("aprltag_36h11");
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& error) {
    const std::string message = error.what();
    EXPECT_NE(message.find("'aprltag_36h11'"), std::string::npos) << message;
    EXPECT_NE(message.find("did you mean apriltag_36h11?"), std::string::npos) << message;
    EXPECT_NE(message.find("aruco_4x4_50, "), std::string::npos) << message;
    EXPECT_NE(message.find("artag"), std::string::npos) << message;
  }
  // OpenCV's names are not ours: its DICT_APRILTAG_* are rotated 180 degrees (family.h).
  EXPECT_THROW(marker_family("DICT_APRILTAG_36h11"), InvalidArgument);
}

}  // namespace
}  // namespace waymark
