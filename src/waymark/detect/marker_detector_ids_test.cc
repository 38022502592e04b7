// Every id of every family, drawn exactly (whole pixels per cell) and tiled many to an image, is
// detected with its family, id and corner order, and nothing else is detected.
#include <waymark/detect/marker_detector.h>

#include <algorithm>
#include <cstring>
#include <map>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

namespace waymark {
namespace {

constexpr int kPxPerCell = 2;
constexpr int kTilesPerRow = 64;

struct Sheet {
  cv::Mat gray;
  std::map<int, std::array<Eigen::Vector2d, 4>> truth;  // id -> TL, TR, BR, BL
};

// Markers first_id .. first_id + count - 1, each with a quiet zone of one cell shared with its
// neighbours.
Sheet draw_sheet(const MarkerFamily& family, int first_id, int count) {
  const int cells = family.grid_cells();
  const int pitch = (cells + 1) * kPxPerCell;
  const int rows = (count + kTilesPerRow - 1) / kTilesPerRow;
  Sheet sheet;
  sheet.gray = cv::Mat(rows * pitch + kPxPerCell, kTilesPerRow * pitch + kPxPerCell, CV_8UC1,
                       cv::Scalar(255));
  for (int i = 0; i < count; ++i) {
    const int id = first_id + i;
    const int ox = kPxPerCell + (i % kTilesPerRow) * pitch;
    const int oy = kPxPerCell + (i / kTilesPerRow) * pitch;
    const std::uint64_t code = family.code(id);
    for (int y = 0; y < cells; ++y) {
      for (int x = 0; x < cells; ++x) {
        if (family.is_white(code, MarkerCell{x, y})) continue;
        for (int r = 0; r < kPxPerCell; ++r) {
          std::memset(sheet.gray.ptr<std::uint8_t>(oy + y * kPxPerCell + r) + ox + x * kPxPerCell,
                      0, kPxPerCell);
        }
      }
    }
    const double side = cells * kPxPerCell;
    const Eigen::Vector2d tl(ox - 0.5, oy - 0.5);
    sheet.truth[id] = {tl, tl + Eigen::Vector2d(side, 0), tl + Eigen::Vector2d(side, side),
                       tl + Eigen::Vector2d(0, side)};
  }
  return sheet;
}

TEST(MarkerDetectorIds, EveryIdOfEveryFamilyIsFoundWithItsCorners) {
  constexpr int kIdsPerSheet = 64 * 48;
  for (std::string_view name : marker_family_names()) {
    SCOPED_TRACE(std::string(name));
    MarkerDetectorOptions options;
    options.families = {std::string(name)};
    // Results do not depend on the thread count (marker_detector_rendered_test checks it); two
    // threads halve this test's wall time on CI.
    options.threads = 2;
    const MarkerDetector detector(options);
    const MarkerFamily& family = marker_family(name);
    int found = 0;
    for (int first = 0; first < family.code_count(); first += kIdsPerSheet) {
      const Sheet sheet =
          draw_sheet(family, first, std::min(kIdsPerSheet, family.code_count() - first));
      const std::vector<MarkerDetection> detections = detector.detect(view_of(sheet.gray));
      std::map<int, int> seen;
      for (const MarkerDetection& d : detections) {
        ASSERT_EQ(d.family, &family);
        const auto truth = sheet.truth.find(d.id);
        ASSERT_NE(truth, sheet.truth.end()) << "unexpected id " << d.id;
        ASSERT_EQ(++seen[d.id], 1) << "id " << d.id << " reported twice";
        for (int k = 0; k < 4; ++k) {
          ASSERT_LT((d.corners_px[k] - truth->second[k]).norm(), 0.5)
              << "id " << d.id << " corner " << k << " at " << d.corners_px[k].transpose()
              << ", drawn at " << truth->second[k].transpose();
        }
        EXPECT_EQ(d.hamming, 0);
      }
      found += static_cast<int>(seen.size());
      for (const auto& [id, corners] : sheet.truth) {
        if (!seen.count(id)) ADD_FAILURE() << "id " << id << " not found";
        if (::testing::Test::HasFailure()) break;
      }
      if (::testing::Test::HasFailure()) return;
    }
    EXPECT_EQ(found, family.code_count());
  }
}

}  // namespace
}  // namespace waymark
