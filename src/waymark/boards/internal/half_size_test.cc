#include <waymark/boards/internal/half_size.h>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <waymark/boards/internal/random_image_test.h>

namespace waymark::internal {
namespace {

using test::random_image;

TEST(HalfSize, EqualsOpenCVsAreaResizeForEvenSizes) {
  for (const cv::Size size :
       {cv::Size(2, 2), cv::Size(6, 4), cv::Size(38, 10), cv::Size(640, 48)}) {
    const cv::Mat image = random_image(size.width, size.height, 11 + size.width);
    cv::Mat halved, reference;
    half_size(view_of(image), halved);
    cv::resize(image, reference, cv::Size(size.width / 2, size.height / 2), 0, 0, cv::INTER_AREA);
    ASSERT_EQ(halved.size(), reference.size());
    EXPECT_EQ(cv::countNonZero(halved != reference), 0) << size;
  }
}

TEST(HalfSize, DropsAnOddLastRowAndColumn) {
  const cv::Mat image = random_image(7, 5, 3);
  cv::Mat halved, even_part;
  half_size(view_of(image), halved);
  half_size(view_of(image(cv::Rect(0, 0, 6, 4)).clone()), even_part);
  ASSERT_EQ(halved.size(), cv::Size(3, 2));
  EXPECT_EQ(cv::countNonZero(halved != even_part), 0);
}

TEST(HalfSize, ReadsAViewWithItsStride) {
  const cv::Mat image = random_image(20, 12, 5);
  const cv::Mat roi = image(cv::Rect(3, 2, 10, 8));
  cv::Mat from_view, from_copy;
  half_size(view_of(roi), from_view);
  half_size(view_of(roi.clone()), from_copy);
  EXPECT_EQ(cv::countNonZero(from_view != from_copy), 0);
}

TEST(HalfSize, TooSmallGivesAnEmptyImage) {
  const cv::Mat image = random_image(1, 9, 1);
  cv::Mat halved;
  half_size(view_of(image), halved);
  EXPECT_TRUE(halved.empty());
}

}  // namespace
}  // namespace waymark::internal
