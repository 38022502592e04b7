#include <waymark/boards/internal/binomial_blur.h>

#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace waymark::internal {
namespace {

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

cv::Mat random_image(int width, int height, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> grey(0, 255);
  cv::Mat image(height, width, CV_8UC1);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x)
      image.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(grey(rng));
  }
  return image;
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
