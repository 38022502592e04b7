// Every id of every family, drawn exactly (whole pixels per cell) and tiled many to an image, is
// detected with its family, id and corner order, and nothing else is detected.
#include <waymark/detect/marker_detector.h>

#include <algorithm>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include <waymark/detect/marker_sheets_test.h>

namespace waymark {
namespace {

constexpr int kPxPerCell = 2;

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
      const test::MarkerSheet sheet = test::draw_marker_sheet(
          family, first, std::min(kIdsPerSheet, family.code_count() - first), kPxPerCell);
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

// AprilTag's apriltag-imgs PNGs and ViSP's renders leave a tagCircle's cells outside the circle
// white, libapriltag's apriltag_to_image (and waymark's print) black: both read.
TEST(MarkerDetectorIds, CircleTagsReadWithTheCellsOutsideTheCircleWhite) {
  for (const std::string_view name : {"apriltag_circle21h7", "apriltag_circle49h12"}) {
    SCOPED_TRACE(std::string(name));
    const MarkerFamily& family = marker_family(name);
    MarkerDetectorOptions options;
    options.families = {std::string(name)};
    const MarkerDetector detector(options);
    const int count = std::min(family.code_count(), 64 * 16);
    const test::MarkerSheet sheet =
        test::draw_marker_sheet(family, 0, count, 3, 0, /*either_white=*/true);
    std::map<int, int> seen;
    for (const MarkerDetection& d : detector.detect(view_of(sheet.gray))) {
      ASSERT_TRUE(sheet.truth.count(d.id)) << "unexpected id " << d.id;
      ++seen[d.id];
      for (int k = 0; k < 4; ++k) {
        EXPECT_LT((d.corners_px[k] - sheet.truth.at(d.id)[k]).norm(), 0.5) << d.id;
      }
    }
    EXPECT_EQ(static_cast<int>(seen.size()), count);
  }
}

// A reversed border is found by the light square inside its black ring and decoded from cells
// inside the printed square only, so it reads with no quiet zone in the image (ViSP's 41h12
// rendered turned by 45 degrees, its corners at the image's top edge); a black border needs the
// light ring around it.
TEST(MarkerDetectorIds, ReversedBordersReadWithTheirQuietZoneOutsideTheImage) {
  for (const std::string_view name : {"apriltag_41h12", "apriltag_52h13", "apriltag_36h11"}) {
    SCOPED_TRACE(std::string(name));
    const MarkerFamily& family = marker_family(name);
    MarkerDetectorOptions options;
    options.families = {std::string(name)};
    const MarkerDetector detector(options);
    const test::MarkerSheet sheet = test::draw_marker_sheet(family, 5, 1, 4);
    // The printed square alone: the sheet's one-cell quiet zone cropped off.
    const int side = family.grid_cells() * 4;
    const cv::Mat printed = sheet.gray(cv::Rect(4, 4, side, side)).clone();
    const std::vector<MarkerDetection> found = detector.detect(view_of(printed));
    if (family.border_polarity() == BorderPolarity::kWhiteInside) {
      ASSERT_EQ(found.size(), 1u);
      EXPECT_EQ(found[0].id, 5);
    } else {
      EXPECT_TRUE(found.empty());
    }
  }
}

}  // namespace
}  // namespace waymark
