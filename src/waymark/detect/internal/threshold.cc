#include <waymark/detect/internal/threshold.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

#include <opencv2/imgproc.hpp>

#include <waymark/core/simd_clones.h>

namespace waymark::internal {
namespace {

// Shares of a neighbourhood's grey range (threshold.h), percent. A pixel in the lowest
// kLowPercent is dark outright: below the 40 % of the light that the deepest shadows in
// the marker benchmark keep, with room for noise, so shadowed paper next to lit paper and ink
// stays above it. kSlopePercent is the drop over kSlopeReachPx that makes a slope or a
// valley: a blurred edge (Gaussian sigma up to about 3 px, motion blur up to 5 px) drops by at
// least a quarter of its step over 2 px, while sensor noise on flat paper stays far below 15 %
// of any range above min_contrast_grey.
constexpr int kLowPercent = 38;
constexpr int kSlopePercent = 15;
constexpr int kSlopeReachPx = 2;
static_assert(kThresholdTilePx == 4, "the tile passes below store a tile's four bytes at once");

// lo[x], hi[x] = min and max of column x over the rows r0..r3 (a tile's rows; repeat the last one
// for a shorter tile).
WAYMARK_SIMD_CLONES void column_range(const std::uint8_t* r0, const std::uint8_t* r1,
                                      const std::uint8_t* r2, const std::uint8_t* r3, int width,
                                      std::uint8_t* lo, std::uint8_t* hi) {
  for (int x = 0; x < width; ++x) {
    lo[x] = std::min(std::min(r0[x], r1[x]), std::min(r2[x], r3[x]));
    hi[x] = std::max(std::max(r0[x], r1[x]), std::max(r2[x], r3[x]));
  }
}

// The mask of pixels [first, end) of one row (threshold.h): in, the rows kSlopeReachPx above and
// below, and the tile values spread over the row. Branch-free integer logic, so the AVX2 clone
// classifies many pixels per instruction.
WAYMARK_SIMD_CLONES void classify_row(const std::uint8_t* __restrict in,
                                      const std::uint8_t* __restrict above,
                                      const std::uint8_t* __restrict below,
                                      const std::uint8_t* __restrict middle,
                                      const std::uint8_t* __restrict low,
                                      const std::uint8_t* __restrict drop, int first, int end,
                                      std::uint8_t* __restrict out) {
  for (int x = first; x < end; ++x) {
    const int p = in[x];
    const int d = drop[x];
    const int across = std::min(in[x - kSlopeReachPx], in[x + kSlopeReachPx]);
    const int along = std::min(above[x], below[x]);
    const int slope = std::min(across, along) < p - d;
    const int valley = (across > p + d) | (along > p + d);
    const int dark = (p < middle[x]) & ((p < low[x]) | slope | valley);
    out[x] = static_cast<std::uint8_t>(255 * dark);
  }
}

// The same for one pixel near the row's ends, its neighbours clamped to the row.
std::uint8_t classify_pixel(const std::uint8_t* in, const std::uint8_t* above,
                            const std::uint8_t* below, const std::uint8_t* middle,
                            const std::uint8_t* low, const std::uint8_t* drop, int width, int x) {
  const int p = in[x];
  const int d = drop[x];
  const int across =
      std::min(in[std::max(0, x - kSlopeReachPx)], in[std::min(width - 1, x + kSlopeReachPx)]);
  const int along = std::min(above[x], below[x]);
  const bool slope = std::min(across, along) < p - d;
  const bool valley = across > p + d || along > p + d;
  return p < middle[x] && (p < low[x] || slope || valley) ? 255 : 0;
}

// Four copies of `value` at `out`, in one store (a loop of four single bytes becomes a call to
// memset, which costs more than the rest of the pass).
void store4(std::uint8_t value, std::uint8_t* out) {
  const std::uint32_t copies = value * 0x01010101u;
  std::memcpy(out, &copies, sizeof copies);
}

}  // namespace

cv::Mat dark_mask(const cv::Mat& gray, int min_contrast_grey) {
  const int width = gray.cols;
  const int height = gray.rows;
  const int tiles_x = (width + kThresholdTilePx - 1) / kThresholdTilePx;
  const int tiles_y = (height + kThresholdTilePx - 1) / kThresholdTilePx;
  const int full_tiles_x = width / kThresholdTilePx;
  cv::Mat tile_min(tiles_y, tiles_x, CV_8UC1);
  cv::Mat tile_max(tiles_y, tiles_x, CV_8UC1);
  // Per row of tiles: the min and max of each column over the tile's rows, then of each tile's
  // columns.
  std::vector<std::uint8_t> column_min(static_cast<std::size_t>(width));
  std::vector<std::uint8_t> column_max(static_cast<std::size_t>(width));
  for (int ty = 0; ty < tiles_y; ++ty) {
    const int y0 = ty * kThresholdTilePx;
    const int last = std::min(height - 1, y0 + kThresholdTilePx - 1);
    auto row = [&](int y) { return gray.ptr<std::uint8_t>(std::min(y, last)); };
    const std::uint8_t* lows = column_min.data();
    const std::uint8_t* highs = column_max.data();
    column_range(row(y0), row(y0 + 1), row(y0 + 2), row(y0 + 3), width, column_min.data(),
                 column_max.data());
    std::uint8_t* mins = tile_min.ptr<std::uint8_t>(ty);
    std::uint8_t* maxs = tile_max.ptr<std::uint8_t>(ty);
    for (int tx = 0; tx < full_tiles_x; ++tx) {
      const std::uint8_t* l = lows + kThresholdTilePx * tx;
      const std::uint8_t* h = highs + kThresholdTilePx * tx;
      mins[tx] = std::min(std::min(l[0], l[1]), std::min(l[2], l[3]));
      maxs[tx] = std::max(std::max(h[0], h[1]), std::max(h[2], h[3]));
    }
    if (full_tiles_x < tiles_x) {
      const int x0 = full_tiles_x * kThresholdTilePx;
      mins[full_tiles_x] = *std::min_element(lows + x0, lows + width);
      maxs[full_tiles_x] = *std::max_element(highs + x0, highs + width);
    }
  }
  // The 3x3 tile neighbourhood keeps the threshold continuous across tile seams.
  const cv::Mat kernel = cv::Mat::ones(3, 3, CV_8UC1);
  cv::erode(tile_min, tile_min, kernel, cv::Point(-1, -1), 1, cv::BORDER_REPLICATE);
  cv::dilate(tile_max, tile_max, kernel, cv::Point(-1, -1), 1, cv::BORDER_REPLICATE);

  cv::Mat mask(height, width, CV_8UC1);
  // Per tile, spread over its pixels once per row of tiles: the middle of the range, the top of
  // its lower part and the drop that makes a slope.
  std::vector<std::uint8_t> row_middle(static_cast<std::size_t>(width));
  std::vector<std::uint8_t> row_low(static_cast<std::size_t>(width));
  std::vector<std::uint8_t> row_drop(static_cast<std::size_t>(width));
  for (int y = 0; y < height; ++y) {
    if (y % kThresholdTilePx == 0) {
      const std::uint8_t* mins = tile_min.ptr<std::uint8_t>(y / kThresholdTilePx);
      const std::uint8_t* maxs = tile_max.ptr<std::uint8_t>(y / kThresholdTilePx);
      for (int tx = 0; tx < tiles_x; ++tx) {
        const int lo = mins[tx];
        const int range = maxs[tx] - lo;
        // 0 marks "no edge here": no pixel value is below it.
        const bool edge = range >= min_contrast_grey;
        const auto middle = static_cast<std::uint8_t>(edge ? lo + (range + 1) / 2 : 0);
        const auto low =
            static_cast<std::uint8_t>(edge ? lo + (kLowPercent * range + 50) / 100 : 0);
        const auto drop = static_cast<std::uint8_t>((kSlopePercent * range + 50) / 100);
        const int x0 = tx * kThresholdTilePx;
        if (tx < full_tiles_x) {
          store4(middle, &row_middle[static_cast<std::size_t>(x0)]);
          store4(low, &row_low[static_cast<std::size_t>(x0)]);
          store4(drop, &row_drop[static_cast<std::size_t>(x0)]);
        } else {
          std::fill(row_middle.begin() + x0, row_middle.end(), middle);
          std::fill(row_low.begin() + x0, row_low.end(), low);
          std::fill(row_drop.begin() + x0, row_drop.end(), drop);
        }
      }
    }
    const std::uint8_t* in = gray.ptr<std::uint8_t>(y);
    const std::uint8_t* above = gray.ptr<std::uint8_t>(std::max(0, y - kSlopeReachPx));
    const std::uint8_t* below = gray.ptr<std::uint8_t>(std::min(height - 1, y + kSlopeReachPx));
    std::uint8_t* out = mask.ptr<std::uint8_t>(y);
    const int first = std::min(kSlopeReachPx, width);
    const int end = std::max(first, width - kSlopeReachPx);
    classify_row(in, above, below, row_middle.data(), row_low.data(), row_drop.data(), first, end,
                 out);
    auto classify_end = [&](int x) {
      out[x] = classify_pixel(in, above, below, row_middle.data(), row_low.data(), row_drop.data(),
                              width, x);
    };
    for (int x = 0; x < first; ++x) classify_end(x);
    for (int x = end; x < width; ++x) classify_end(x);
  }
  return mask;
}

}  // namespace waymark::internal
