#include <waymark/calib/coverage.h>

#include <gtest/gtest.h>

#include <waymark/core/error.h>

namespace waymark {
namespace {

CalibrationView view_with(std::vector<Eigen::Vector2d> corners) {
  CalibrationView view;
  view.corners_px = std::move(corners);
  return view;
}

TEST(Coverage, CountsCornersPerCellOfAnAspectShapedGrid) {
  // 640x480 with 8 cells across: 8x6 cells of 80x80 px.
  const CoverageMap map({view_with({{10, 10}, {79.4, 79.4}, {80, 80}}), view_with({{639, 479}})},
                        640, 480);
  EXPECT_EQ(map.cols(), 8);
  EXPECT_EQ(map.rows(), 6);
  EXPECT_EQ(map.count(0, 0), 2);
  EXPECT_EQ(map.count(1, 1), 1);
  EXPECT_EQ(map.count(7, 5), 1);
  EXPECT_EQ(map.covered_cells(), 3);
  EXPECT_NEAR(map.covered_fraction(), 3.0 / 48, 1e-12);
  EXPECT_EQ(map.empty_image_corners(), (std::vector<std::string>{"top-right", "bottom-left"}));
  EXPECT_EQ(map.text_map()[0], "#.......");
  EXPECT_EQ(map.text_map()[1], ".#......");
  EXPECT_EQ(map.text_map()[5], ".......#");
  EXPECT_EQ(map.summary(),
            "corners in 3 of 48 cells (6 %); none near the top-right, bottom-left image corners");
}

TEST(Coverage, IgnoresCornersOutsideTheImage) {
  const CoverageMap map({view_with({{-0.6, 5}, {640, 5}, {5, 480.2}})}, 640, 480);
  EXPECT_EQ(map.covered_cells(), 0);
}

TEST(Coverage, WideImagesGetFewerRows) {
  const CoverageMap map({}, 1280, 720);
  EXPECT_EQ(map.cols(), 8);
  EXPECT_EQ(map.rows(), 5);
  EXPECT_EQ(map.empty_image_corners().size(), 4u);
}

TEST(Coverage, PictureShowsEmptyCellsRedAndCoveredCellsGreen) {
  const std::vector<CalibrationView> views = {view_with({{40, 40}})};
  const CoverageMap map(views, 640, 480);
  const cv::Mat picture = map.draw(views);
  ASSERT_EQ(picture.type(), CV_8UC3);
  EXPECT_EQ(picture.size(), cv::Size(640, 480));
  const cv::Vec3b covered = picture.at<cv::Vec3b>(70, 70);  // inside cell (0, 0), off the dot
  const cv::Vec3b empty = picture.at<cv::Vec3b>(300, 300);
  EXPECT_GT(covered[1], covered[2]);                                   // BGR: green
  EXPECT_GT(empty[2], empty[1]);                                       // red
  EXPECT_EQ(picture.at<cv::Vec3b>(40, 40), cv::Vec3b(255, 255, 255));  // the corner's dot
}

TEST(Coverage, RefusesAnEmptyImage) {
  EXPECT_THROW(CoverageMap({}, 0, 480), InvalidArgument);
  EXPECT_THROW(CoverageMap({}, 640, 480, 0), InvalidArgument);
}

}  // namespace
}  // namespace waymark
