#include <waymark/markers/foreign_codes.h>

#include <bit>
#include <cstdint>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include <waymark/markers/code_lookup.h>
#include <waymark/markers/family.h>
#include <waymark/markers/print_reading_test.h>

namespace waymark {
namespace {

using test::PrintReading;

PrintReading read_print(const MarkerFamily& seer, const MarkerFamily& other, int id, int turns) {
  return test::read_print(seer, other, other.rotate(other.code(id), turns));
}

TEST(ReferenceCells, AreTheFixedCellsAndTheQuietRingOfBlackBorderedFamilies) {
  // 8 x 8 grid: 28 border cells, then the 36 quiet-zone cells around it.
  const MarkerFamily& tag36 = marker_family("apriltag_36h11");
  ASSERT_EQ(tag36.reference_cells().size(), 64u);
  EXPECT_FALSE(tag36.reference_cells()[0].white);
  EXPECT_TRUE(tag36.reference_cells().back().white);
  EXPECT_EQ(
      tag36.reference_cells().back().cell.x == -1 || tag36.reference_cells().back().cell.x == 8 ||
          tag36.reference_cells().back().cell.y == -1 || tag36.reference_cells().back().cell.y == 8,
      true);
  // A reversed border ends in data cells: its fixed cells only (81 - 41).
  EXPECT_EQ(marker_family("apriltag_41h12").reference_cells().size(), 40u);
  for (const std::string_view name : marker_family_names()) {
    EXPECT_LE(marker_family(name).reference_cells().size(), MarkerFamily::kMaxReferenceCells);
  }
}

TEST(ForeignCodes, HoldTheSixBySixArucoCodesNearestToApriltag36h11) {
  // DICT_6X6_250 ids 28, 46, 157 and 232 lie within 36h11's 5-bit correction of turned 36h11
  // codes: read as 36h11 ids 359, 467, 308 and 421 without this check.
  const MarkerFamily& tag36 = marker_family("apriltag_36h11");
  const MarkerFamily& aruco = marker_family("aruco_6x6_250");
  const CodeLookup lookup(tag36);
  const ForeignCodes foreign(tag36, lookup.max_bits());
  for (const int id : {28, 46, 157, 232}) {
    SCOPED_TRACE(id);
    for (int turns = 0; turns < 4; ++turns) {
      const PrintReading reading = read_print(tag36, aruco, id, turns);
      const std::optional<CodeMatch> match = lookup.find(reading.code);
      ASSERT_TRUE(match) << "within 36h11's correction";
      EXPECT_GT(match->hamming, 0);
      const std::optional<ForeignMatch> rival =
          foreign.rival(reading.code, reading.references, match->hamming);
      ASSERT_TRUE(rival);
      EXPECT_EQ(rival->distance, 0);
      // The print is aruco_6x6_1000's (whose first 250 codes are aruco_6x6_250's).
      EXPECT_EQ(rival->family->name(), "aruco_6x6_1000");
      EXPECT_EQ(rival->id, id);
    }
  }
}

TEST(ForeignCodes, LeaveOutPrintsThatAreTheFamilysOwnMarkers) {
  // aruco_6x6_250's codes are aruco_6x6_1000's first 250: a 6x6_250 marker read by 6x6_1000's
  // decoder is its own marker of the same id, never a rival of it.
  const MarkerFamily& big = marker_family("aruco_6x6_1000");
  const ForeignCodes foreign(big, 4);
  for (int id = 0; id < 250; ++id) {
    const PrintReading reading = read_print(big, marker_family("aruco_6x6_250"), id, 0);
    EXPECT_FALSE(foreign.rival(reading.code, reading.references, 0)) << id;
  }
  // Two aruco_4x4_1000 codes are apriltag_16h5 codes: the same prints, so no rivals of 16h5.
  const MarkerFamily& tag16 = marker_family("apriltag_16h5");
  const ForeignCodes foreign16(tag16, 2);
  const MarkerFamily& aruco4 = marker_family("aruco_4x4_1000");
  const CodeLookup exact(tag16, 0);
  int same_prints = 0;
  for (int id = 0; id < aruco4.code_count(); ++id) {
    const PrintReading reading = read_print(tag16, aruco4, id, 0);
    if (!exact.find(reading.code)) continue;
    ++same_prints;
    EXPECT_FALSE(foreign16.rival(reading.code, reading.references, 0)) << id;
  }
  EXPECT_EQ(same_prints, 2);
}

TEST(ForeignCodes, ReversedBordersOfTheSameSideAreRivals) {
  // apriltag_circle49h12 carries the black ring, white ring and 3x3 centre of apriltag_41h12
  // around a border square of five cells: every circle49h12 print is among 41h12's rivals, at
  // distance 0 from what 41h12's sampler reads of it.
  const MarkerFamily& tag41 = marker_family("apriltag_41h12");
  const MarkerFamily& circle49 = marker_family("apriltag_circle49h12");
  const ForeignCodes foreign(tag41, 5);
  for (const int id : {0, 1, 777, 65534}) {
    const PrintReading reading = read_print(tag41, circle49, id, 1);
    const std::optional<ForeignMatch> rival = foreign.rival(reading.code, reading.references, 0);
    ASSERT_TRUE(rival) << id;
    EXPECT_EQ(rival->distance, 0);
  }
  // custom48h12 prints a black 2x2 centre where 52h13 has data: a 52h13 marker read by
  // custom48h12's sampler differs from custom48h12's own reference colours there, and its rival
  // (the 52h13 print) explains those cells too.
  const MarkerFamily& custom = marker_family("apriltag_custom48h12");
  const MarkerFamily& tag52 = marker_family("apriltag_52h13");
  const ForeignCodes foreign48(custom, 5);
  const ReferenceColours own = printed_reference_colours(custom);
  int with_other_references = 0;
  for (int id = 0; id < tag52.code_count(); id += 7) {
    const PrintReading reading = read_print(custom, tag52, id, 0);
    if (reading.references == own) continue;
    ++with_other_references;
    const int wrong = static_cast<int>((reading.references ^ own).count());
    const std::optional<ForeignMatch> rival =
        foreign48.rival(reading.code, reading.references, wrong);
    ASSERT_TRUE(rival) << id;
    EXPECT_EQ(rival->distance, 0) << id;
  }
  EXPECT_GT(with_other_references, 6000);
}

TEST(ForeignCodes, PrintsAtAnotherScaleMustExplainTheCellsStrictlyBetter) {
  // An aruco_4x4 marker's quad sampled as an 8-cell grid repeats rows and columns of its 6-cell
  // print. That reading is a rival only when strictly closer than the reading of an own id.
  const MarkerFamily& mip = marker_family("aruco_mip_36h12");
  const MarkerFamily& aruco4 = marker_family("aruco_4x4_50");
  const ForeignCodes foreign(mip, 5);
  // Cell centre (x + 0.5) / 8 of the printed square lies in 4x4 cell floor((x + 0.5) * 6 / 8).
  const std::uint64_t printed = aruco4.code(3);
  const std::uint64_t code = mip.read_code([&](const MarkerCell& cell) {
    const auto at = [](int v) { return static_cast<int>((v + 0.5) * 6 / 8); };
    return aruco4.is_white(printed, MarkerCell{at(cell.x), at(cell.y)});
  });
  const ReferenceColours own = printed_reference_colours(mip);
  EXPECT_FALSE(foreign.rival(code, own, 0));
  const std::optional<ForeignMatch> rival = foreign.rival(code, own, 1);
  ASSERT_TRUE(rival);
  EXPECT_EQ(rival->distance, 0);
  EXPECT_EQ(rival->family->grid_cells(), 6);
}

TEST(ForeignCodes, FindTheNearestPrintWithinTheDistanceOnly) {
  // One data cell flipped away from a foreign print: found at distance 1, not within 0.
  const MarkerFamily& tag36 = marker_family("apriltag_36h11");
  const ForeignCodes foreign(tag36, 5);
  const PrintReading reading = read_print(tag36, marker_family("artag"), 100, 0);
  const std::uint64_t flipped = reading.code ^ (std::uint64_t{1} << 7);
  EXPECT_FALSE(foreign.rival(flipped, reading.references, 0));
  const std::optional<ForeignMatch> rival = foreign.rival(flipped, reading.references, 1);
  ASSERT_TRUE(rival);
  EXPECT_EQ(rival->distance, 1);
  // A wrong reference cell counts like a wrong data cell.
  ReferenceColours references = reading.references;
  references.flip(0);
  EXPECT_FALSE(foreign.rival(reading.code, references, 0));
  EXPECT_EQ(foreign.rival(reading.code, references, 1)->distance, 1);
  EXPECT_GT(foreign.size(), 20000u);
}

}  // namespace
}  // namespace waymark
