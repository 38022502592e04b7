#pragma once
// Sensor noise: a cheap estimate of it, and how much to smooth the searched image against it.

#include <opencv2/core/mat.hpp>

namespace waymark::internal {

// Standard deviation of the image's pixel noise, grey levels, estimated from the 3x3 second
// difference [1 -2 1; -2 4 -2; 1 -2 1] (zero on any linear ramp; 6 sigma on white noise) at every
// 8th pixel of every 8th row. The lower quartile of its magnitude is used, not the mean: edges and
// texture inflate the large responses, while a quarter of even a busy scene is smooth enough.
// 0 for images smaller than 3 x 3.
double estimate_noise_grey(const cv::Mat& gray);

// Gaussian sigma (px of the searched image) against noise of `noise_grey`. 0 up to a fifth of
// `min_contrast_grey`: the 12 x 12 px grey range of white noise is about 5.3 sigma, so below that
// noise rarely passes the threshold's contrast test (threshold.h) and the image is searched
// unchanged. Above, the sigma that brings the noise to an eighth of `min_contrast_grey` (a
// Gaussian of s px divides white noise by about 2 sqrt(pi) s), capped at 3 px.
double search_smoothing_sigma_px(double noise_grey, int min_contrast_grey);

}  // namespace waymark::internal
