#include <waymark/detect/internal/threshold.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace waymark::internal {
namespace {

// threshold.h's rule pixel by pixel, as plainly as it reads: the neighbourhood is the pixel's
// 4x4 tile (shorter at the right and bottom ends) and the tiles around it that exist; its range
// [lo, hi] needs min_contrast_grey; the lower part ends at lo + 38 % of the range, the middle is
// lo + half the range (halves round up, percentages to the nearest grey level); a slope or valley
// is a drop of 15 % of the range to a pixel 2 px away (clamped to the image).
cv::Mat reference_dark_mask(const cv::Mat& gray, int min_contrast_grey) {
  const int width = gray.cols;
  const int height = gray.rows;
  cv::Mat mask(height, width, CV_8UC1, cv::Scalar(0));
  auto at = [&](int x, int y) {
    return int{gray.at<std::uint8_t>(std::clamp(y, 0, height - 1), std::clamp(x, 0, width - 1))};
  };
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const int tx = x / 4;
      const int ty = y / 4;
      int lo = 255;
      int hi = 0;
      for (int ny = std::max(0, 4 * (ty - 1)); ny < std::min(height, 4 * (ty + 2)); ++ny) {
        for (int nx = std::max(0, 4 * (tx - 1)); nx < std::min(width, 4 * (tx + 2)); ++nx) {
          lo = std::min(lo, at(nx, ny));
          hi = std::max(hi, at(nx, ny));
        }
      }
      const int range = hi - lo;
      if (range < min_contrast_grey) continue;
      const int p = at(x, y);
      const int middle = lo + (range + 1) / 2;
      const int low = lo + (38 * range + 50) / 100;
      const int drop = (15 * range + 50) / 100;
      const int left = at(x - 2, y);
      const int right = at(x + 2, y);
      const int up = at(x, y - 2);
      const int down = at(x, y + 2);
      const bool slope = std::min({left, right, up, down}) < p - drop;
      const bool valley = std::min(left, right) > p + drop || std::min(up, down) > p + drop;
      const bool dark = p < middle && (p < low || slope || valley);
      mask.at<std::uint8_t>(y, x) = dark ? 255 : 0;
    }
  }
  return mask;
}

// A test image: uniform noise, or a grey background with random dark and light rectangles, lines
// and blur (edges, slopes and thin valleys of every width).
cv::Mat test_image(int rows, int cols, bool rendered, std::mt19937& rng) {
  cv::Mat image(rows, cols, CV_8UC1);
  if (!rendered) {
    cv::randu(image, 0, 256);
    return image;
  }
  std::uniform_int_distribution<int> grey(0, 255);
  std::uniform_int_distribution<int> px_x(-4, cols + 4);
  std::uniform_int_distribution<int> px_y(-4, rows + 4);
  image.setTo(grey(rng));
  for (int k = 0; k < 12; ++k) {
    const cv::Point a(px_x(rng), px_y(rng));
    const cv::Point b(px_x(rng), px_y(rng));
    if (k % 3 == 0) {
      cv::line(image, a, b, cv::Scalar(grey(rng)), 1 + k % 2);
    } else {
      cv::rectangle(image, a, b, cv::Scalar(grey(rng)), cv::FILLED);
    }
  }
  if (std::min(rows, cols) >= 3) cv::GaussianBlur(image, image, cv::Size(3, 3), 1.0);
  cv::Mat noise(rows, cols, CV_8UC1);
  cv::randu(noise, 0, 6);
  return image + noise;
}

void expect_same_as_reference(const cv::Mat& gray, int min_contrast_grey, const std::string& what) {
  const cv::Mat expected = reference_dark_mask(gray, min_contrast_grey);
  const cv::Mat mask = dark_mask(gray, min_contrast_grey);
  ASSERT_EQ(mask.type(), CV_8UC1) << what;
  ASSERT_EQ(mask.size(), gray.size()) << what;
  EXPECT_EQ(cv::countNonZero(mask != expected), 0) << what;
}

// Sizes around every step of the implementation's widths (1, 4-pixel tiles, 32-pixel runs) and
// rows shorter than one run.
TEST(DarkMask, MatchesThePlainRuleOnOddSizes) {
  std::mt19937 rng(4711);
  const cv::Size sizes[] = {{1, 1},  {5, 3},   {3, 5},   {2, 9},  {31, 4},  {32, 7},
                            {33, 6}, {37, 29}, {63, 13}, {64, 5}, {67, 45}, {130, 17}};
  for (const cv::Size& size : sizes) {
    for (const bool rendered : {false, true}) {
      for (const int contrast : {1, 20, 90}) {
        const cv::Mat gray = test_image(size.height, size.width, rendered, rng);
        expect_same_as_reference(gray, contrast,
                                 std::to_string(size.width) + "x" + std::to_string(size.height) +
                                     (rendered ? " rendered" : " noise") + ", contrast " +
                                     std::to_string(contrast));
      }
    }
  }
}

// The image as a window of a larger one: rows further apart than its width, and pixels outside
// the window that must not count.
TEST(DarkMask, MatchesThePlainRuleWithAnyStride) {
  std::mt19937 rng(815);
  for (const cv::Rect window :
       {cv::Rect(3, 2, 37, 21), cv::Rect(1, 5, 70, 9), cv::Rect(0, 0, 3, 2)}) {
    const cv::Mat parent = test_image(40, 90, true, rng);
    const cv::Mat gray = parent(window);
    ASSERT_GT(gray.step[0], static_cast<std::size_t>(gray.cols));
    expect_same_as_reference(
        gray, 20, "window " + std::to_string(window.width) + "x" + std::to_string(window.height));
  }
}

// Flat regions are never dark, whatever the threshold; the rule sees an edge only where the range
// reaches min_contrast_grey.
TEST(DarkMask, FlatImagesAndLowContrastGiveNothing) {
  for (const int grey : {0, 128, 255}) {
    const cv::Mat flat(19, 45, CV_8UC1, cv::Scalar(grey));
    EXPECT_EQ(cv::countNonZero(dark_mask(flat, 1)), 0) << grey;
  }
  cv::Mat step(16, 40, CV_8UC1, cv::Scalar(200));
  step.colRange(20, 40).setTo(181);
  EXPECT_EQ(cv::countNonZero(dark_mask(step, 20)), 0);
  EXPECT_GT(cv::countNonZero(dark_mask(step, 19)), 0);
}

}  // namespace
}  // namespace waymark::internal
