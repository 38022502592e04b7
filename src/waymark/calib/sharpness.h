#pragma once
// How blurred a view of a checkerboard is, measured on the board's own edges: a blurred view
// gives corners that are less precise, and a view blurred by motion gives corners that are
// biased along the motion.

#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include <waymark/boards/checkerboard.h>

namespace waymark {

// The blur of the board's edges as the standard deviation, in pixels, of a Gaussian that would
// blur a perfect step edge as much. Each edge between two neighbouring inner corners is
// sampled across at its midpoint: for a Gaussian-blurred step of contrast C the steepest slope
// is C / (sqrt(2 pi) sigma), so sigma = C / (sqrt(2 pi) max slope). The median over all edges
// is returned. A sharp, well-focused image gives about 0.5..0.9 px (the pixel's own area and
// the interpolation); values of 2 px and more mean visible defocus or motion blur.
// `corners_px` holds every corner of `grid` in the board's order; `gray` is CV_8UC1. Returns
// a negative value when no edge could be measured (squares under ~6 px, corners at the
// border). Throws InvalidArgument for a wrong image type or corner count.
double estimate_edge_blur_px(const cv::Mat& gray, const CheckerboardGrid& grid,
                             const std::vector<Eigen::Vector2d>& corners_px);

}  // namespace waymark
