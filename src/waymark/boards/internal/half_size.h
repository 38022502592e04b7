#pragma once
// One pyramid step: the image halved in each direction, each output pixel the rounded mean of a
// 2x2 block ((a + b + c + d + 2) / 4, rounded down), so that level pixel x covers full-size
// pixels 2x and 2x + 1. For even sizes this is what cv::resize with INTER_AREA computes; an odd
// last row or column is dropped. Written as one branch-free loop per row, which the compiler
// vectorises: OpenCV's resize spent more instructions per pixel on the same result than the
// saddle response does.

#include <opencv2/core/mat.hpp>

#include <waymark/core/image_view.h>

namespace waymark::internal {

// Writes the halved image into `out` (reallocated to width / 2 x height / 2 when needed,
// CV_8UC1). Images narrower or shorter than 2 pixels give an empty `out`.
void half_size(const GrayImageView& image, cv::Mat& out);

}  // namespace waymark::internal
