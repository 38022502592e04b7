#pragma once
// The image-space stages of the renderer after the geometry (sim/scene.h lists the order).
// All work on a CV_32F image of grey levels in place, except the last two.

#include <cstdint>
#include <vector>

#include <opencv2/core/mat.hpp>

#include <waymark/sim/scene.h>

namespace waymark::sim_internal {

void apply_lighting(const Lighting& lighting, cv::Mat& image);
void paint_occluders(const std::vector<Occluder>& occluders, cv::Mat& image);
void apply_blur(const Blur& blur, cv::Mat& image);
// Adds zero-mean Gaussian noise of `sigma_grey`, drawn from a generator seeded with `seed`.
void add_noise(double sigma_grey, std::uint64_t seed, cv::Mat& image);
// The unsharp mask of Sharpening (nothing when its amount is 0).
void apply_sharpening(const Sharpening& sharpening, cv::Mat& image);
// Rounds to the nearest grey level and saturates to 0..255: CV_32F -> CV_8UC1.
cv::Mat quantize(const cv::Mat& image);
// Encodes and decodes as JPEG at `quality` (1..100).
cv::Mat jpeg_round_trip(const cv::Mat& gray, int quality);

}  // namespace waymark::sim_internal
