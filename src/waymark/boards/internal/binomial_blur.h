#pragma once
// A 5x5 binomial blur ([1 4 6 4 1] / 16 in each direction: a Gaussian of sigma 1 px to within
// 0.01 of each tap), computed in 16-bit integers so it vectorises 16 pixels to an AVX2
// instruction: the smoothing before the saddle response, where OpenCV's bit-exact GaussianBlur
// cost a fifth of a detection. Borders reflect about the edge pixel (OpenCV's BORDER_REFLECT_101).

#include <opencv2/core/mat.hpp>

#include <waymark/core/image_view.h>

namespace waymark::internal {

// Writes the blurred image into `out` (reallocated to the image's size when needed, CV_8UC1),
// rounded to the nearest grey level. Images narrower or shorter than 3 pixels are copied.
void binomial_blur5(const GrayImageView& image, cv::Mat& out);

}  // namespace waymark::internal
