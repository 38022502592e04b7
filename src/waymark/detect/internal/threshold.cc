#include <waymark/detect/internal/threshold.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace waymark::internal {

cv::Mat dark_mask(const cv::Mat& gray, int min_contrast_grey) {
  const int width = gray.cols;
  const int height = gray.rows;
  const int tiles_x = (width + kThresholdTilePx - 1) / kThresholdTilePx;
  const int tiles_y = (height + kThresholdTilePx - 1) / kThresholdTilePx;
  cv::Mat tile_min(tiles_y, tiles_x, CV_8UC1, cv::Scalar(255));
  cv::Mat tile_max(tiles_y, tiles_x, CV_8UC1, cv::Scalar(0));
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* row = gray.ptr<std::uint8_t>(y);
    std::uint8_t* mins = tile_min.ptr<std::uint8_t>(y / kThresholdTilePx);
    std::uint8_t* maxs = tile_max.ptr<std::uint8_t>(y / kThresholdTilePx);
    for (int tx = 0; tx < tiles_x; ++tx) {
      const int x0 = tx * kThresholdTilePx;
      const int x1 = std::min(width, x0 + kThresholdTilePx);
      std::uint8_t lo = mins[tx];
      std::uint8_t hi = maxs[tx];
      for (int x = x0; x < x1; ++x) {
        lo = std::min(lo, row[x]);
        hi = std::max(hi, row[x]);
      }
      mins[tx] = lo;
      maxs[tx] = hi;
    }
  }
  // The 3x3 tile neighbourhood keeps the threshold continuous across tile seams.
  const cv::Mat kernel = cv::Mat::ones(3, 3, CV_8UC1);
  cv::erode(tile_min, tile_min, kernel, cv::Point(-1, -1), 1, cv::BORDER_REPLICATE);
  cv::dilate(tile_max, tile_max, kernel, cv::Point(-1, -1), 1, cv::BORDER_REPLICATE);

  cv::Mat mask(height, width, CV_8UC1);
  std::vector<std::uint8_t> row_threshold(static_cast<std::size_t>(width));
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* mins = tile_min.ptr<std::uint8_t>(y / kThresholdTilePx);
    const std::uint8_t* maxs = tile_max.ptr<std::uint8_t>(y / kThresholdTilePx);
    if (y % kThresholdTilePx == 0) {
      for (int x = 0; x < width; ++x) {
        const int lo = mins[x / kThresholdTilePx];
        const int hi = maxs[x / kThresholdTilePx];
        // 0 marks "no edge here": no pixel value is below it.
        row_threshold[static_cast<std::size_t>(x)] =
            hi - lo < min_contrast_grey ? 0 : static_cast<std::uint8_t>((lo + hi + 1) / 2);
      }
    }
    const std::uint8_t* in = gray.ptr<std::uint8_t>(y);
    std::uint8_t* out = mask.ptr<std::uint8_t>(y);
    for (int x = 0; x < width; ++x) {
      out[x] = in[x] < row_threshold[static_cast<std::size_t>(x)] ? 255 : 0;
    }
  }
  return mask;
}

}  // namespace waymark::internal
