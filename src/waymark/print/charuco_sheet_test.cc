#include <waymark/print/charuco_sheet.h>

#include <cstdint>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <waymark/boards/board_detector.h>
#include <waymark/core/error.h>
#include <waymark/core/image_view.h>

namespace waymark {
namespace {

// The page as printed at 150 dpi is the board of the spec: every inner corner found with its id,
// where the layout puts it.
TEST(CharucoSheet, PrintedPageIsTheBoardOfTheSpec) {
  const CharucoBoardSpec board{5, 7, 0.03, 0.015, "aruco_6x6_250"};
  const CharucoSheet sheet = charuco_sheet(board, parse_paper("a4"));
  EXPECT_NEAR(sheet.page.width_m, 0.210, 1e-9);
  EXPECT_NEAR(sheet.page.height_m, 0.297, 1e-9);
  constexpr int kDpi = 150;
  const std::vector<std::uint8_t> png = page_png(sheet.page, kDpi);
  const cv::Mat image = cv::imdecode(png, cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(image.empty());
  const BoardDetection detection = BoardDetector(board).detect(view_of(image));
  ASSERT_EQ(detection.markers.size(), 17u);
  ASSERT_EQ(detection.points.size(), 24u);
  const double px_per_m = kDpi / 0.0254;
  for (const BoardPoint& p : detection.points) {
    const int col = p.id % 4 + 1;
    const int row = p.id / 4 + 1;
    const double x = (sheet.board_left_m + col * board.square_m) * px_per_m - 0.5;
    const double y = (sheet.board_top_m + row * board.square_m) * px_per_m - 0.5;
    EXPECT_NEAR(p.px.x(), x, 0.75) << p.id;  // edges rounded to whole pixels
    EXPECT_NEAR(p.px.y(), y, 0.75) << p.id;
  }
}

TEST(CharucoSheet, TooBigForThePaperSaysSo) {
  const CharucoBoardSpec board{10, 14, 0.04, 0.03, "aruco_6x6_250"};
  EXPECT_THROW(charuco_sheet(board, parse_paper("a4")), InvalidArgument);
  EXPECT_NO_THROW(charuco_sheet(board, parse_paper("fit")));
  EXPECT_THROW(
      charuco_sheet(CharucoBoardSpec{1, 5, 0.04, 0.02, "aruco_6x6_250"}, parse_paper("fit")),
      InvalidArgument);
}

}  // namespace
}  // namespace waymark
