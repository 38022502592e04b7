#include <waymark/print/checkerboard_sheet.h>

#include <cmath>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <waymark/core/error.h>

namespace waymark {
namespace {

constexpr double kMetresPerInch = 0.0254;

bool inked(const VectorPage& page, double x_m, double y_m) {
  for (const PageRect& r : page.black_rects) {
    if (x_m > r.x_m && x_m < r.x_m + r.width_m && y_m > r.y_m && y_m < r.y_m + r.height_m) {
      return true;
    }
  }
  return false;
}

TEST(CheckerboardSheet, SquaresMarginAndLabelOnFitPaper) {
  const Checkerboard board(CheckerboardGrid{4, 3}, 0.020);
  const CheckerboardSheet sheet = checkerboard_sheet(board, parse_paper("fit"));
  // 5 x 4 squares of 20 mm with a 20 mm margin: 140 x 120 mm, plus the 6 mm label band.
  EXPECT_NEAR(sheet.page.width_m, 0.140, 1e-12);
  EXPECT_NEAR(sheet.page.height_m, 0.126, 1e-12);
  EXPECT_NEAR(sheet.board_left_m, 0.020, 1e-12);
  EXPECT_NEAR(sheet.board_top_m, 0.020, 1e-12);
  for (int row = 0; row < 4; ++row) {
    for (int col = 0; col < 5; ++col) {
      const double x = 0.020 + (col + 0.5) * 0.020;
      const double y = 0.020 + (row + 0.5) * 0.020;
      // Black top-left square, alternating.
      EXPECT_EQ(inked(sheet.page, x, y), (col + row) % 2 == 0) << col << ", " << row;
    }
  }
  // The margin is white: no ink outside the squares.
  for (const PageRect& r : sheet.page.black_rects) {
    EXPECT_GE(r.x_m, 0.020 - 1e-12);
    EXPECT_GE(r.y_m, 0.020 - 1e-12);
    EXPECT_LE(r.x_m + r.width_m, 0.120 + 1e-12);
    EXPECT_LE(r.y_m + r.height_m, 0.100 + 1e-12);
  }
  EXPECT_EQ(sheet.page.black_rects.size(), 10u);  // half of the 20 squares
  ASSERT_EQ(sheet.page.labels.size(), 1u);
  EXPECT_EQ(sheet.page.labels[0].text, "checkerboard 4x3 inner corners (5x4 squares), square 20mm");
  EXPECT_GT(sheet.page.labels[0].baseline_y_m - kLabelFontSizeM, 0.120);
  EXPECT_LE(sheet.page.labels[0].baseline_y_m, sheet.page.height_m);
}

TEST(CheckerboardSheet, LabelWiderThanTinyBoardWidensThePage) {
  const Checkerboard board(CheckerboardGrid{2, 2}, 0.002);
  const CheckerboardSheet sheet = checkerboard_sheet(board, parse_paper("fit"));
  const std::string& label = sheet.page.labels.at(0).text;
  EXPECT_NEAR(sheet.page.width_m, estimated_text_width_m(label, kLabelFontSizeM), 1e-12);
  EXPECT_NO_THROW(sheet.page.validate());
}

TEST(CheckerboardSheet, CentredOnA4AndLandscapeWhenWide) {
  // 10 x 7 squares of 20 mm with margins: 240 x 180 mm, + 6 mm label: only landscape holds it
  // (a4 leaves 190 x 277 mm inside the margins, or 277 x 190 mm turned).
  const Checkerboard wide(CheckerboardGrid{9, 6}, 0.020);
  const CheckerboardSheet sheet = checkerboard_sheet(wide, parse_paper("a4"));
  EXPECT_DOUBLE_EQ(sheet.page.width_m, 0.297);
  EXPECT_DOUBLE_EQ(sheet.page.height_m, 0.210);
  EXPECT_NEAR(sheet.board_left_m, 0.5 * (0.297 - 0.240) + 0.020, 1e-12);
  EXPECT_NEAR(sheet.board_top_m, 0.5 * (0.210 - 0.186) + 0.020, 1e-12);
  const Checkerboard too_big(CheckerboardGrid{9, 6}, 0.025);
  try {
    checkerboard_sheet(too_big, parse_paper("a4"));
    FAIL() << "a 300 x 231 mm board fits a4";  // 25 mm squares
  } catch (const InvalidArgument& error) {
    EXPECT_NE(std::string(error.what()).find("9x6 inner corners (10x7 squares)"), std::string::npos)
        << error.what();
    // Landscape: 12 squares across 277 mm, 9 squares + the 6 mm label band down 190 mm:
    // (190 - 6) / 9 = 20.44 mm. No word of ids, which a board does not have.
    EXPECT_NE(std::string(error.what()).find("the largest square of this grid that fits is 20.4mm"),
              std::string::npos)
        << error.what();
    EXPECT_EQ(std::string(error.what()).find("ids"), std::string::npos) << error.what();
  }
  // The size it names fits, and a tenth of a millimetre more does not.
  EXPECT_NO_THROW(checkerboard_sheet(Checkerboard({9, 6}, 0.0204), parse_paper("a4")));
  EXPECT_THROW(checkerboard_sheet(Checkerboard({9, 6}, 0.0205), parse_paper("a4")),
               InvalidArgument);
}

TEST(CheckerboardSheet, PngSquaresSampleBackAtTheirPhysicalPlaces) {
  const Checkerboard board(CheckerboardGrid{3, 2}, 0.030);
  const CheckerboardSheet sheet = checkerboard_sheet(board, parse_paper("fit"));
  const cv::Mat gray = cv::imdecode(page_png(sheet.page, 100), cv::IMREAD_GRAYSCALE);
  const double px_per_m = 100 / kMetresPerInch;
  // The page is 180 x 150 mm + 6 mm at 100 dpi: 708.66 -> 709 by 614.17 -> 614 px.
  EXPECT_EQ(gray.cols, 709);
  EXPECT_EQ(gray.rows, 614);
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 4; ++col) {
      const int x = static_cast<int>((sheet.board_left_m + (col + 0.5) * 0.030) * px_per_m);
      const int y = static_cast<int>((sheet.board_top_m + (row + 0.5) * 0.030) * px_per_m);
      EXPECT_EQ(gray.at<std::uint8_t>(y, x), (col + row) % 2 == 0 ? 0 : 255);
    }
  }
}

}  // namespace
}  // namespace waymark
