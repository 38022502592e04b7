#include <waymark/boards/internal/binomial_blur.h>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <waymark/boards/internal/random_image_test.h>

namespace waymark::internal {
namespace {

using test::random_image;

// The same filter in floating point by OpenCV, rounded: the reference.
cv::Mat reference_blur(const cv::Mat& image) {
  const cv::Mat kernel = (cv::Mat_<float>(1, 5) << 1, 4, 6, 4, 1) / 16.0f;
  cv::Mat blurred;
  cv::sepFilter2D(image, blurred, CV_32F, kernel, kernel, cv::Point(-1, -1), 0,
                  cv::BORDER_REFLECT_101);
  cv::Mat rounded;
  blurred.convertTo(rounded, CV_8U);
  return rounded;
}

TEST(BinomialBlur, MatchesTheFloatingPointFilterToOneGreyLevel) {
  for (const cv::Size size : {cv::Size(3, 3), cv::Size(4, 7), cv::Size(37, 5), cv::Size(640, 48)}) {
    const cv::Mat image = random_image(size.width, size.height, 7 + size.width);
    cv::Mat blurred;
    binomial_blur5(view_of(image), blurred);
    ASSERT_EQ(blurred.size(), image.size());
    cv::Mat difference;
    cv::absdiff(blurred, reference_blur(image), difference);
    double worst = 0;
    cv::minMaxLoc(difference, nullptr, &worst);
    EXPECT_LE(worst, 1) << size;
  }
}

TEST(BinomialBlur, KeepsAFlatImageAndExtremeGreys) {
  for (const int grey : {0, 255}) {
    const cv::Mat image(9, 11, CV_8UC1, cv::Scalar(grey));
    cv::Mat blurred;
    binomial_blur5(view_of(image), blurred);
    EXPECT_EQ(cv::countNonZero(blurred != grey), 0) << grey;
  }
}

TEST(BinomialBlur, AStrideWiderThanTheImageIsRespected) {
  const cv::Mat big = random_image(50, 20, 3);
  const cv::Mat roi = big(cv::Rect(5, 3, 30, 12));
  cv::Mat blurred;
  binomial_blur5(view_of(roi), blurred);
  cv::Mat difference;
  cv::absdiff(blurred, reference_blur(roi.clone()), difference);
  double worst = 0;
  cv::minMaxLoc(difference, nullptr, &worst);
  EXPECT_LE(worst, 1);
}

}  // namespace
}  // namespace waymark::internal
