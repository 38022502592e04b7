// No marker of one built-in family is read as a marker of another: every code of every family,
// drawn exactly in each of its four turns, is looked for with every other family's default
// decoder (foreign_codes.h says why this needs more than each family's own minimum distance).
#include <waymark/detect/marker_detector.h>

#include <algorithm>
#include <cstdint>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include <waymark/detect/marker_sheets_test.h>
#include <waymark/markers/foreign_codes.h>
#include <waymark/markers/internal/hamming_index.h>
#include <waymark/markers/internal/turned_codes.h>
#include <waymark/markers/print_reading_test.h>

namespace waymark {
namespace {

// Whether `a` and `b` print the same cells (in some turn): then the marker belongs to both
// families (aruco_6x6_250 inside aruco_6x6_1000, two aruco_4x4 codes that are apriltag_16h5
// codes) and reading it as either is right.
bool same_print(const MarkerFamily& a, int a_id, const MarkerFamily& b, int b_id) {
  if (a.grid_cells() != b.grid_cells()) return false;
  for (int turn = 0; turn < 4; ++turn) {
    const std::uint64_t a_code = a.rotate(a.code(a_id), turn);
    bool same = true;
    for (int y = 0; y < a.grid_cells() && same; ++y) {
      for (int x = 0; x < a.grid_cells() && same; ++x) {
        same = a.is_white(a_code, MarkerCell{x, y}) == b.is_white(b.code(b_id), MarkerCell{x, y});
      }
    }
    if (same) return true;
  }
  return false;
}

// 2 px per cell: the scale where the most quads of every family are found (the every-id test
// finds every marker there), and where sub-patterns of large markers come closest to small
// families' markers.
constexpr int kPxPerCell = 2;
constexpr int kIdsPerSheet = 64 * 48;

TEST(MarkerDetectorCrossFamily, NoCodeOfAFamilyReadsAsAnotherFamilysMarker) {
  int drawn = 0;
  int wrong = 0;
  for (const std::string_view name : marker_family_names()) {
    SCOPED_TRACE(std::string(name));
    const MarkerFamily& family = marker_family(name);
    MarkerDetectorOptions options;
    options.families.clear();
    for (const std::string_view other : marker_family_names()) {
      if (other != name) options.families.emplace_back(other);
    }
    // The result does not depend on the thread count; two halve the wall time on CI.
    options.threads = 2;
    const MarkerDetector detector(options);
    for (int turns = 0; turns < 4; ++turns) {
      for (int first = 0; first < family.code_count(); first += kIdsPerSheet) {
        const test::MarkerSheet sheet = test::draw_marker_sheet(
            family, first, std::min(kIdsPerSheet, family.code_count() - first), kPxPerCell, turns);
        drawn += static_cast<int>(sheet.truth.size());
        for (const MarkerDetection& d : detector.detect(view_of(sheet.gray))) {
          const Eigen::Vector2d centre =
              0.25 * (d.corners_px[0] + d.corners_px[1] + d.corners_px[2] + d.corners_px[3]);
          const int drawn_id = sheet.id_at(centre);
          if (family.has_id(drawn_id) && same_print(family, drawn_id, *d.family, d.id)) continue;
          ++wrong;
          ADD_FAILURE() << name << " id " << drawn_id << " turned " << turns << " read as "
                        << d.family->name() << " id " << d.id << " (" << d.hamming
                        << " bits corrected) at (" << centre.x() << ", " << centre.y() << ")";
        }
      }
    }
  }
  // Every code of all 28 families in four turns.
  EXPECT_GT(drawn, 4 * 160000);
  EXPECT_EQ(wrong, 0);
}

// A print as cells, white or not, row-major: another family's marker with some cells changed.
struct Grid {
  int cells = 0;
  std::vector<bool> white;
};

Grid grid_of(const MarkerFamily& family, std::uint64_t printed) {
  Grid grid{family.grid_cells(), {}};
  for (int y = 0; y < grid.cells; ++y) {
    for (int x = 0; x < grid.cells; ++x) grid.white.push_back(family.is_white(printed, {x, y}));
  }
  return grid;
}

// The grid drawn with `px_per_cell` px per cell and a one-cell quiet zone.
cv::Mat draw_grid(const Grid& grid, int px_per_cell) {
  const int side = (grid.cells + 2) * px_per_cell;
  cv::Mat gray(side, side, CV_8UC1, cv::Scalar(255));
  for (int y = 0; y < grid.cells; ++y) {
    for (int x = 0; x < grid.cells; ++x) {
      if (grid.white[static_cast<std::size_t>(y * grid.cells + x)]) continue;
      gray(cv::Rect((x + 1) * px_per_cell, (y + 1) * px_per_cell, px_per_cell, px_per_cell))
          .setTo(0);
    }
  }
  return gray;
}

// A marker of another family whose print lies D cells (data and reference cells) from one of a
// family's own ids: with floor(D / 2) of those cells changed to the id's colours it is still
// closer to its own print, or as close, and must not be read as the family's; with one cell more
// the id may read (where that is within its correction). So one wrong cell never turns a marker
// of another family into one of these, as it could with a correction that stops short of the
// other family's codes by a bit (apriltag_36h11's 5 bits, DICT_6X6_1000 codes 4 bits from it).
TEST(MarkerDetectorCrossFamily, AForeignMarkerReadsOnlyWithMoreThanHalfItsDifferingCellsMisread) {
  constexpr int kPx = 4;
  constexpr std::size_t kNearestPerPair = 40;
  int cases = 0;
  int read_with_one_more = 0;
  for (const std::string_view name : marker_family_names()) {
    const MarkerFamily& family = marker_family(name);
    const MarkerDetectorOptions defaults;
    const int bits = defaults.bit_errors_for(family);
    if (bits == 0) continue;  // only exact codes read: a foreign marker needs all D cells wrong
    MarkerDetectorOptions options;
    options.families = {std::string(name)};
    const MarkerDetector detector(options);
    const ReferenceColours own = printed_reference_colours(family);
    const std::vector<std::uint64_t> own_turned = internal::turned_codes(family);
    const internal::HammingIndex own_codes(own_turned, family.bit_count(), 2 * bits);
    const auto references = family.reference_cells();
    for (const std::string_view other_name : marker_family_names()) {
      const MarkerFamily& other = marker_family(other_name);
      if (&other == &family || other.border_polarity() != family.border_polarity() ||
          other.border_side_cells() != family.border_side_cells()) {
        continue;
      }
      SCOPED_TRACE(std::string(other_name) + " seen by " + std::string(name));
      // The other family's prints within reach (D - floor(D / 2) cells from an id is inside the
      // correction), nearest first: all of them would take minutes (160 000, most between the
      // big reversed-border families), the nearest are the hardest.
      struct Near {
        int distance;
        int id;
        std::uint32_t entry;
      };
      std::vector<Near> near;
      for (int id = 0; id < other.code_count(); ++id) {
        const test::PrintReading reading = test::read_print(family, other, other.code(id));
        const int reference_mismatch = static_cast<int>((reading.references ^ own).count());
        const auto nearest = own_codes.nearest(reading.code, 2 * bits - reference_mismatch);
        if (!nearest) continue;
        const int distance = nearest->distance + reference_mismatch;
        if (distance == 0) continue;  // the same print: a marker of both families
        near.push_back(Near{distance, id, nearest->entry});
      }
      std::sort(near.begin(), near.end(), [](const Near& a, const Near& b) {
        return a.distance != b.distance ? a.distance < b.distance : a.id < b.id;
      });
      if (near.size() > kNearestPerPair) near.resize(kNearestPerPair);
      for (const auto& [distance, id, entry] : near) {
        const std::uint64_t printed = other.code(id);
        const test::PrintReading reading = test::read_print(family, other, printed);
        // The cells that differ, as cells of the other's grid, data cells first; cells in its
        // quiet zone cannot be changed on its print and are left.
        const std::uint64_t target = own_turned[entry];
        std::vector<std::pair<MarkerCell, bool>> differing;  // cell, the id's colour there
        for (int bit = 0; bit < family.bit_count(); ++bit) {
          const std::uint64_t mask = std::uint64_t{1} << (family.bit_count() - 1 - bit);
          if ((reading.code & mask) == (target & mask)) continue;
          differing.emplace_back(test::cell_of_other(family, other, family.bit_cell(bit)),
                                 (target & mask) != 0);
        }
        for (std::size_t i = 0; i < references.size(); ++i) {
          if (reading.references[i] == own[i]) continue;
          differing.emplace_back(test::cell_of_other(family, other, references[i].cell),
                                 references[i].white);
        }
        std::erase_if(differing, [&](const auto& d) { return !test::inside(other, d.first); });
        const int half = distance / 2;
        if (static_cast<int>(differing.size()) <= half) continue;
        Grid grid = grid_of(other, printed);
        for (int k = 0; k <= half; ++k) {
          const auto& [cell, white] = differing[static_cast<std::size_t>(k)];
          if (k == half) {
            // floor(D / 2) cells changed: still at least as close to the other family's print.
            const std::vector<MarkerDetection> found =
                detector.detect(view_of(draw_grid(grid, kPx)));
            ++cases;
            EXPECT_TRUE(found.empty()) << other_name << " id " << id << ", " << distance
                                       << " cells from " << name << " id " << entry / 4 << ", "
                                       << half << " changed: read as id " << found.front().id;
          }
          grid.white[static_cast<std::size_t>(cell.y * grid.cells + cell.x)] = white;
        }
        if (distance - half - 1 <= bits &&
            !detector.detect(view_of(draw_grid(grid, kPx))).empty()) {
          ++read_with_one_more;
        }
      }
    }
  }
  // The pairs exist (36h11 and the 6x6 families, 52h13 and custom48h12, 41h12 and the circles),
  // and with one cell more the detector does read some of them: the cases reach the decoder.
  EXPECT_GT(cases, 1000);
  EXPECT_GT(read_with_one_more, 0);
  std::cout << cases << " foreign prints within reach, " << read_with_one_more
            << " read as the nearer id once more than half their differing cells changed\n";
}

}  // namespace
}  // namespace waymark
