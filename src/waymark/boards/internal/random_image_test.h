#pragma once
// Test helper: an image of uniformly random greys, seeded, for kernels checked pixel by pixel
// against OpenCV's reference filters.

#include <cstdint>
#include <random>

#include <opencv2/core/mat.hpp>

namespace waymark::internal::test {

inline cv::Mat random_image(int width, int height, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> grey(0, 255);
  cv::Mat image(height, width, CV_8UC1);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      image.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(grey(rng));
    }
  }
  return image;
}

}  // namespace waymark::internal::test
