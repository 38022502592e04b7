#include <waymark/print/marker_sheet.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/aruco.hpp>
#include <opencv2/imgcodecs.hpp>

#include <waymark/core/error.h>
#include <waymark/io/temp_folder_test.h>

namespace waymark {
namespace {

constexpr double kMetresPerInch = 0.0254;

struct RectMm {
  double x, y, w, h;
};

// The black rectangles of an SVG written by page_svg(), in mm (the white page rectangle, which
// carries fill="white", is skipped).
std::vector<RectMm> svg_black_rects(const std::string& svg) {
  std::vector<RectMm> rects;
  const std::regex rect(
      "<rect x=\"([-0-9.]+)\" y=\"([-0-9.]+)\" width=\"([0-9.]+)\" height=\"([0-9.]+)\"/>");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), rect); it != std::sregex_iterator();
       ++it) {
    rects.push_back(
        {std::stod((*it)[1]), std::stod((*it)[2]), std::stod((*it)[3]), std::stod((*it)[4])});
  }
  return rects;
}

bool inked(const std::vector<RectMm>& rects, double x_mm, double y_mm) {
  for (const RectMm& r : rects) {
    if (x_mm > r.x && x_mm < r.x + r.w && y_mm > r.y && y_mm < r.y + r.h) return true;
  }
  return false;
}

std::string svg_attribute(const std::string& svg, const std::string& name) {
  std::smatch match;
  const std::regex pattern("<svg [^>]*" + name + "=\"([^\"]*)\"");
  EXPECT_TRUE(std::regex_search(svg, match, pattern)) << name;
  return match.empty() ? "" : match[1].str();
}

MarkerSheetOptions options_for(double side_m, std::string_view paper = "fit") {
  MarkerSheetOptions options;
  options.side_m = side_m;
  options.paper = parse_paper(paper);
  return options;
}

TEST(MarkerSheet, SvgOfAruco4x4Id0RebuildsTheFamilysCells) {
  const MarkerFamily& family = marker_family("aruco_4x4_50");
  const std::vector<int> ids = {0};
  const MarkerSheet sheet = marker_sheet(family, ids, options_for(0.050));
  const std::string svg = page_svg(sheet.page);
  // 6 cells of 50/6 mm, one cell of quiet zone on each side: 50 + 2 * 8.3333 = 66.6667 mm wide,
  // plus the 6 mm label band below.
  EXPECT_EQ(svg_attribute(svg, "width"), "66.6667mm");
  EXPECT_EQ(svg_attribute(svg, "height"), "72.6667mm");
  EXPECT_EQ(svg_attribute(svg, "viewBox"), "0 0 66.6667 72.6667");

  const std::vector<RectMm> rects = svg_black_rects(svg);
  const double cell_mm = 50.0 / 6;
  const std::uint64_t code = family.code(0);
  int black_cells = 0;
  for (int row = 0; row < 6; ++row) {
    for (int col = 0; col < 6; ++col) {
      const bool black = inked(rects, cell_mm * (col + 1.5), cell_mm * (row + 1.5));
      EXPECT_EQ(black, !family.is_white(code, {col, row})) << "cell " << col << ", " << row;
      // ArUco's border ring is black whatever the code.
      if (row == 0 || row == 5 || col == 0 || col == 5) {
        EXPECT_TRUE(black);
      }
      black_cells += black;
    }
  }
  EXPECT_LT(rects.size(), static_cast<std::size_t>(black_cells)) << "cells were not merged";
  // The quiet zone stays white: every ink lies inside the printed square.
  for (const RectMm& r : rects) {
    EXPECT_GE(r.x, cell_mm - 1e-3);
    EXPECT_GE(r.y, cell_mm - 1e-3);
    EXPECT_LE(r.x + r.w, 7 * cell_mm + 1e-3);
    EXPECT_LE(r.y + r.h, 7 * cell_mm + 1e-3);
  }
  EXPECT_NE(svg.find(">aruco_4x4_50 id 0, 50mm</text>"), std::string::npos) << svg;
}

TEST(MarkerSheet, EveryFamilyKindFollowsItsRenderingRule) {
  for (const char* name : {"apriltag_36h11", "apriltag_41h12", "apriltag_circle21h7", "artag"}) {
    const MarkerFamily& family = marker_family(name);
    const std::vector<int> ids = {1};
    const MarkerSheet sheet = marker_sheet(family, ids, options_for(0.040));
    const std::vector<RectMm> rects = svg_black_rects(page_svg(sheet.page));
    const int cells = family.grid_cells();
    const double cell_mm = 40.0 / cells;
    const double left_mm = sheet.markers[0].left_m * 1e3;
    const double top_mm = sheet.markers[0].top_m * 1e3;
    const std::uint64_t code = family.code(1);
    for (int row = 0; row < cells; ++row) {
      for (int col = 0; col < cells; ++col) {
        EXPECT_EQ(inked(rects, left_mm + cell_mm * (col + 0.5), top_mm + cell_mm * (row + 0.5)),
                  !family.is_white(code, {col, row}))
            << name << " cell " << col << ", " << row;
      }
    }
  }
}

TEST(MarkerSheet, PngAt300DpiDecodesToEveryMarkersCode) {
  TempFolder folder;
  const MarkerFamily& family = marker_family("aruco_4x4_50");
  const std::vector<int> ids = parse_id_list("0-5", family);
  const MarkerSheet sheet = marker_sheet(family, ids, options_for(0.030));
  const std::filesystem::path path = folder / "sheet.png";
  write_vector_page(path, sheet.page, PageWriteOptions{300});
  const cv::Mat gray = cv::imread(path.string(), cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(gray.empty());
  const double px_per_m = 300 / kMetresPerInch;
  EXPECT_EQ(gray.cols, std::lround(sheet.page.width_m * px_per_m));
  EXPECT_EQ(gray.rows, std::lround(sheet.page.height_m * px_per_m));
  ASSERT_EQ(sheet.markers.size(), 6u);
  const double cell_m = 0.030 / 6;
  for (const PlacedMarker& marker : sheet.markers) {
    const std::uint64_t read = family.read_code([&](MarkerCell cell) {
      const double x = (marker.left_m + (cell.x + 0.5) * cell_m) * px_per_m;
      const double y = (marker.top_m + (cell.y + 0.5) * cell_m) * px_per_m;
      return gray.at<std::uint8_t>(static_cast<int>(y), static_cast<int>(x)) > 127;
    });
    EXPECT_EQ(read, family.code(marker.id)) << "id " << marker.id;
  }
}

// An independent reader: OpenCV's own ArUco detector must find every marker of the printed
// sheet with its id, corners where the layout put them.
TEST(MarkerSheet, OpenCvArucoDetectsThePrintedSheet) {
  const MarkerFamily& family = marker_family("aruco_4x4_50");
  const std::vector<int> ids = parse_id_list("0,3,7-9", family);
  const MarkerSheet sheet = marker_sheet(family, ids, options_for(0.020));
  constexpr int kDpi = 150;
  const cv::Mat gray = cv::imdecode(page_png(sheet.page, kDpi), cv::IMREAD_GRAYSCALE);
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> found;
  cv::aruco::detectMarkers(gray, cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50),
                           corners, found);
  ASSERT_EQ(found.size(), ids.size());
  const double px_per_m = kDpi / kMetresPerInch;
  for (const PlacedMarker& marker : sheet.markers) {
    const auto it = std::find(found.begin(), found.end(), marker.id);
    ASSERT_NE(it, found.end()) << "id " << marker.id;
    const cv::Point2f top_left = corners[static_cast<std::size_t>(it - found.begin())][0];
    // OpenCV's corner lies on the outer edge of the border; pixel centres sit half a pixel in.
    EXPECT_NEAR(top_left.x, marker.left_m * px_per_m - 0.5, 1.0) << "id " << marker.id;
    EXPECT_NEAR(top_left.y, marker.top_m * px_per_m - 0.5, 1.0) << "id " << marker.id;
  }
}

TEST(MarkerSheet, FitGridIsSquareishAndQuietZonesDoNotOverlap) {
  const MarkerFamily& family = marker_family("aruco_4x4_50");
  const std::vector<int> ids = {0, 1, 2, 3, 4, 5};
  const MarkerSheet sheet = marker_sheet(family, ids, options_for(0.060));
  ASSERT_EQ(sheet.markers.size(), 6u);
  const double quiet_m = 0.010;  // one cell of 60/6 mm
  // Three columns, two rows: 3 x 80 mm wide, 2 x (80 + 6) mm high.
  EXPECT_NEAR(sheet.page.width_m, 0.240, 1e-9);
  EXPECT_NEAR(sheet.page.height_m, 0.172, 1e-9);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    EXPECT_EQ(sheet.markers[i].id, ids[i]);
    for (std::size_t j = i + 1; j < ids.size(); ++j) {
      const double dx = std::abs(sheet.markers[i].left_m - sheet.markers[j].left_m);
      const double dy = std::abs(sheet.markers[i].top_m - sheet.markers[j].top_m);
      // The framed squares (side + 2 quiet) of two markers must not overlap.
      EXPECT_TRUE(dx >= 0.060 + 2 * quiet_m - 1e-9 || dy >= 0.060 + 2 * quiet_m - 1e-9)
          << i << " vs " << j;
    }
  }
  // Each label sits below its quiet zone.
  ASSERT_EQ(sheet.page.labels.size(), 6u);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    EXPECT_GT(sheet.page.labels[i].baseline_y_m - kLabelFontSizeM,
              sheet.markers[i].top_m + 0.060 + quiet_m);
  }
  EXPECT_EQ(sheet.page.labels[3].text, "aruco_4x4_50 id 3, 60mm");
}

TEST(MarkerSheet, LabelsOfReversedBordersStateBothSides) {
  const std::vector<int> ids = {0};
  const MarkerSheet tag41 = marker_sheet(marker_family("apriltag_41h12"), ids, options_for(0.090));
  ASSERT_EQ(tag41.page.labels.size(), 1u);
  EXPECT_EQ(tag41.page.labels[0].text, "apriltag_41h12 id 0, 90mm (AprilTag size 50mm)");
  // The wider label widens the slot, and still sits below the quiet zone.
  EXPECT_GE(tag41.page.width_m,
            estimated_text_width_m(tag41.page.labels[0].text, kLabelFontSizeM) - 1e-12);
  EXPECT_GT(tag41.page.labels[0].baseline_y_m - kLabelFontSizeM,
            tag41.markers[0].top_m + 0.090 + 0.010);

  const MarkerSheet tag36 = marker_sheet(marker_family("apriltag_36h11"), ids, options_for(0.080));
  ASSERT_EQ(tag36.page.labels.size(), 1u);
  EXPECT_EQ(tag36.page.labels[0].text, "apriltag_36h11 id 0, 80mm");
}

TEST(MarkerSizeText, GivesBothMeasuresOnlyWhereTheyDiffer) {
  EXPECT_EQ(marker_size_text(marker_family("apriltag_41h12"), 0.09), "90mm (AprilTag size 50mm)");
  EXPECT_EQ(marker_size_text(marker_family("apriltag_52h13"), 0.1), "100mm (AprilTag size 60mm)");
  EXPECT_EQ(marker_size_text(marker_family("apriltag_36h11"), 0.08), "80mm");
  EXPECT_EQ(marker_size_text(marker_family("aruco_6x6_250"), 0.05), "50mm");
  EXPECT_THROW(marker_size_text(marker_family("apriltag_41h12"), 0), InvalidArgument);
}

TEST(MarkerSheet, A4PagesTakeAsManyColumnsAsFitAndRejectTooMuch) {
  const MarkerFamily& family = marker_family("aruco_4x4_50");
  const std::vector<int> six = {0, 1, 2, 3, 4, 5};
  // Slots of 66.67 x 72.67 mm: two across the 190 mm wide printable area, three rows.
  const MarkerSheet sheet = marker_sheet(family, six, options_for(0.050, "a4"));
  EXPECT_DOUBLE_EQ(sheet.page.width_m, 0.210);
  EXPECT_DOUBLE_EQ(sheet.page.height_m, 0.297);
  EXPECT_NEAR(sheet.markers[1].top_m, sheet.markers[0].top_m, 1e-12);
  EXPECT_GT(sheet.markers[2].top_m, sheet.markers[0].top_m);
  for (const PlacedMarker& marker : sheet.markers) {
    EXPECT_GE(marker.left_m, kPaperMarginM);
    EXPECT_LE(marker.left_m + 0.050, 0.210 - kPaperMarginM);
  }
  const std::vector<int> fifty = parse_id_list("0-49", family);
  try {
    marker_sheet(family, fifty, options_for(0.050, "a4"));
    FAIL() << "50 markers of 50 mm fit an a4 page";
  } catch (const InvalidArgument& error) {
    EXPECT_NE(std::string(error.what()).find("fewer ids"), std::string::npos) << error.what();
  }
  const std::vector<int> one = {0};
  EXPECT_THROW(marker_sheet(family, one, options_for(0.300, "letter")), InvalidArgument);
}

TEST(MarkerSheet, RejectsBadIdsAndOptions) {
  const MarkerFamily& family = marker_family("aruco_4x4_50");
  const std::vector<int> out_of_range = {3, 50};
  try {
    marker_sheet(family, out_of_range, options_for(0.050));
    FAIL() << "id 50 accepted";
  } catch (const InvalidArgument& error) {
    EXPECT_NE(std::string(error.what()).find("has 50 ids"), std::string::npos) << error.what();
  }
  EXPECT_THROW(marker_sheet(family, std::vector<int>{}, options_for(0.050)), InvalidArgument);
  EXPECT_THROW(marker_sheet(family, std::vector<int>{0}, options_for(0.0)), InvalidArgument);
  MarkerSheetOptions negative_quiet = options_for(0.050);
  negative_quiet.quiet_zone_cells = -1;
  EXPECT_THROW(negative_quiet.validate(), InvalidArgument);
}

TEST(ParseIdList, RangesAndLists) {
  const MarkerFamily& family = marker_family("aruco_4x4_50");
  EXPECT_EQ(parse_id_list("0-5", family), (std::vector<int>{0, 1, 2, 3, 4, 5}));
  EXPECT_EQ(parse_id_list("0,3,7-9", family), (std::vector<int>{0, 3, 7, 8, 9}));
  EXPECT_EQ(parse_id_list("12", family), (std::vector<int>{12}));
  EXPECT_EQ(parse_id_list("9,2", family), (std::vector<int>{9, 2}));
  EXPECT_EQ(parse_id_list("49", family), (std::vector<int>{49}));
}

TEST(ParseIdList, BadFormsThrow) {
  const MarkerFamily& family = marker_family("aruco_4x4_50");
  for (const char* bad : {"", ",", "1,", ",1", "a", "1-", "-1", "5-3", "1-2-3", "1,,2", " 1", "3,3",
                          "0-4,2", "1.5"}) {
    EXPECT_THROW(parse_id_list(bad, family), InvalidArgument) << "'" << bad << "'";
  }
  try {
    parse_id_list("0-99999999", family);
    FAIL() << "range beyond the family accepted";
  } catch (const InvalidArgument& error) {
    EXPECT_NE(std::string(error.what()).find("has 50 ids (0..49)"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace waymark
