#include <waymark/detect/internal/threshold.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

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
static_assert(kThresholdTilePx == 4, "the tile passes below take a tile's four bytes as one word");

// The passes below work on 32 pixels (8 tiles) at once: one AVX2 register, two SSE2 ones.
constexpr int kLanes = 32;
constexpr int kLaneTiles = kLanes / kThresholdTilePx;
using Bytes = std::uint8_t __attribute__((vector_size(kLanes)));
using Words = std::uint32_t __attribute__((vector_size(kLanes)));
using TileBytes = std::uint8_t __attribute__((vector_size(kLaneTiles)));
using TileShorts = std::uint16_t __attribute__((vector_size(2 * kLaneTiles)));

// The per-tile values of one row of tiles, spread over its pixels (one byte per pixel), and per
// 32 pixels whether any of them has an edge nearby.
struct TileRow {
  std::vector<std::uint8_t> middle;  // middle of the range; 0 where the range is too small
  // Top of the range's dark part, and the drop that makes a slope or a valley: left as they were
  // where middle is 0 (they decide nothing there).
  std::vector<std::uint8_t> low;
  std::vector<std::uint8_t> drop;
  std::vector<std::uint8_t> has_edge;  // per 32 pixels: nonzero if some middle is
};

// The three values of one tile from its neighbourhood's min and max (threshold.h). A middle of 0
// marks "no edge here": no pixel value is below it.
struct TileValues {
  std::uint8_t middle;
  std::uint8_t low;
  std::uint8_t drop;
};
TileValues tile_values(int lo, int hi, int min_contrast_grey) {
  const int range = hi - lo;
  const bool edge = range >= min_contrast_grey;
  return {static_cast<std::uint8_t>(edge ? lo + (range + 1) / 2 : 0),
          static_cast<std::uint8_t>(edge ? lo + (kLowPercent * range + 50) / 100 : 0),
          static_cast<std::uint8_t>((kSlopePercent * range + 50) / 100)};
}

// mins[t], maxs[t] = min and max of tile t's pixels in the rows r0..r3 (a tile's rows; repeat the
// last one for a shorter tile). Eight tiles at a time: the min over the rows per column, then over
// each tile's four columns by halving within each 32-bit word, whose low byte ends up the tile's.
WAYMARK_SIMD_CLONES void tile_ranges(const std::uint8_t* r0, const std::uint8_t* r1,
                                     const std::uint8_t* r2, const std::uint8_t* r3, int width,
                                     std::uint8_t* mins, std::uint8_t* maxs) {
  int x = 0;
  for (; x + kLanes <= width; x += kLanes) {
    Bytes a, b, c, d;
    std::memcpy(&a, r0 + x, sizeof a);
    std::memcpy(&b, r1 + x, sizeof b);
    std::memcpy(&c, r2 + x, sizeof c);
    std::memcpy(&d, r3 + x, sizeof d);
    const Bytes ab_lo = a < b ? a : b;
    const Bytes cd_lo = c < d ? c : d;
    const Bytes ab_hi = a < b ? b : a;
    const Bytes cd_hi = c < d ? d : c;
    Bytes lo = ab_lo < cd_lo ? ab_lo : cd_lo;
    Bytes hi = ab_hi < cd_hi ? cd_hi : ab_hi;
    for (int shift = 8; shift <= 16; shift *= 2) {
      const Bytes lo_next = reinterpret_cast<Bytes>(reinterpret_cast<Words>(lo) >> shift);
      const Bytes hi_next = reinterpret_cast<Bytes>(reinterpret_cast<Words>(hi) >> shift);
      lo = lo < lo_next ? lo : lo_next;
      hi = hi < hi_next ? hi_next : hi;
    }
    const TileBytes tile_lo = __builtin_shufflevector(lo, lo, 0, 4, 8, 12, 16, 20, 24, 28);
    const TileBytes tile_hi = __builtin_shufflevector(hi, hi, 0, 4, 8, 12, 16, 20, 24, 28);
    std::memcpy(mins + x / kThresholdTilePx, &tile_lo, sizeof tile_lo);
    std::memcpy(maxs + x / kThresholdTilePx, &tile_hi, sizeof tile_hi);
  }
  for (; x < width; x += kThresholdTilePx) {
    int lo = 255;
    int hi = 0;
    for (int c = x; c < std::min(width, x + kThresholdTilePx); ++c) {
      lo = std::min({lo, int{r0[c]}, int{r1[c]}, int{r2[c]}, int{r3[c]}});
      hi = std::max({hi, int{r0[c]}, int{r1[c]}, int{r2[c]}, int{r3[c]}});
    }
    mins[x / kThresholdTilePx] = static_cast<std::uint8_t>(lo);
    maxs[x / kThresholdTilePx] = static_cast<std::uint8_t>(hi);
  }
}

// The min and max of every tile, row by row, with one more tile at each end of a row that repeats
// the end tile: the neighbourhood below then needs no test for the row's ends.
struct TileGrid {
  int tiles_x = 0;
  int tiles_y = 0;
  std::size_t stride = 0;
  std::vector<std::uint8_t> min;
  std::vector<std::uint8_t> max;

  TileGrid(int x, int y)
      : tiles_x(x),
        tiles_y(y),
        // The padding, and room for tile_ranges()' eight-tile stores.
        stride(static_cast<std::size_t>(x + 2 + kLaneTiles)),
        min(stride * static_cast<std::size_t>(y)),
        max(stride * static_cast<std::size_t>(y)) {}
  // Tile 0 of row `ty`; tiles -1 and tiles_x are the padding.
  std::uint8_t* min_row(int ty) { return &min[stride * static_cast<std::size_t>(ty) + 1]; }
  std::uint8_t* max_row(int ty) { return &max[stride * static_cast<std::size_t>(ty) + 1]; }
  void pad_row(int ty) {
    for (std::uint8_t* row : {min_row(ty), max_row(ty)}) {
      row[-1] = row[0];
      row[tiles_x] = row[tiles_x - 1];
    }
  }
};

// mins[t], maxs[t] = min and max over tile t of row `ty` and the tiles around it that exist (the
// 3x3 tile neighbourhood keeps the threshold continuous across tile seams): over the three rows
// first, into `column_min` and `column_max` (tiles_x + 2 bytes, padding included), then along them.
WAYMARK_SIMD_CLONES void neighbourhood_ranges(TileGrid& grid, int ty, std::uint8_t* column_min,
                                              std::uint8_t* column_max, std::uint8_t* mins,
                                              std::uint8_t* maxs) {
  const int up = std::max(0, ty - 1);
  const int down = std::min(grid.tiles_y - 1, ty + 1);
  const std::uint8_t* min_a = grid.min_row(up) - 1;
  const std::uint8_t* min_b = grid.min_row(ty) - 1;
  const std::uint8_t* min_c = grid.min_row(down) - 1;
  const std::uint8_t* max_a = grid.max_row(up) - 1;
  const std::uint8_t* max_b = grid.max_row(ty) - 1;
  const std::uint8_t* max_c = grid.max_row(down) - 1;
  const int padded = grid.tiles_x + 2;
  // lo[i] = min of a0[i], b0[i], c0[i] and hi[i] = max of a1[i], b1[i], c1[i], for i < count.
  auto min_max3 = [](const std::uint8_t* a0, const std::uint8_t* b0, const std::uint8_t* c0,
                     const std::uint8_t* a1, const std::uint8_t* b1, const std::uint8_t* c1,
                     int count, std::uint8_t* __restrict lo, std::uint8_t* __restrict hi) {
    int i = 0;
    for (; i + kLanes <= count; i += kLanes) {
      Bytes a, b, c;
      std::memcpy(&a, a0 + i, sizeof a);
      std::memcpy(&b, b0 + i, sizeof b);
      std::memcpy(&c, c0 + i, sizeof c);
      Bytes m = a < b ? a : b;
      m = m < c ? m : c;
      std::memcpy(lo + i, &m, sizeof m);
      std::memcpy(&a, a1 + i, sizeof a);
      std::memcpy(&b, b1 + i, sizeof b);
      std::memcpy(&c, c1 + i, sizeof c);
      m = a < b ? b : a;
      m = m < c ? c : m;
      std::memcpy(hi + i, &m, sizeof m);
    }
    for (; i < count; ++i) {
      lo[i] = std::min(std::min(a0[i], b0[i]), c0[i]);
      hi[i] = std::max(std::max(a1[i], b1[i]), c1[i]);
    }
  };
  min_max3(min_a, min_b, min_c, max_a, max_b, max_c, padded, column_min, column_max);
  min_max3(column_min, column_min + 1, column_min + 2, column_max, column_max + 1, column_max + 2,
           grid.tiles_x, mins, maxs);
}

// Fills `row` from the neighbourhood min and max of each tile of a row of tiles (tile_values()),
// eight tiles at a time in 16-bit lanes.
WAYMARK_SIMD_CLONES void spread_tiles(const std::uint8_t* mins, const std::uint8_t* maxs, int width,
                                      int min_contrast_grey, TileRow& row) {
  const int full_tiles = width / kThresholdTilePx;
  std::fill(row.has_edge.begin(), row.has_edge.end(), 0);
  // Above any range, so no tile is an edge, for any min_contrast_grey above 255.
  const auto contrast = static_cast<std::uint16_t>(std::clamp(min_contrast_grey, 0, 256));
  // Each tile's byte copied to its four pixels.
  auto spread = [](TileBytes tile, std::uint8_t* out) {
    const Bytes pixels =
        __builtin_shufflevector(tile, tile, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3, 4, 4, 4,
                                4, 5, 5, 5, 5, 6, 6, 6, 6, 7, 7, 7, 7);
    std::memcpy(out, &pixels, sizeof pixels);
  };
  int t = 0;
  for (; t + kLaneTiles <= full_tiles; t += kLaneTiles) {
    TileBytes lo8, hi8;
    std::memcpy(&lo8, mins + t, sizeof lo8);
    std::memcpy(&hi8, maxs + t, sizeof hi8);
    const TileShorts lo = __builtin_convertvector(lo8, TileShorts);
    const TileShorts range = __builtin_convertvector(hi8, TileShorts) - lo;
    const TileShorts edge = reinterpret_cast<TileShorts>(range >= contrast);
    const TileShorts middle = edge & (lo + (range + 1) / 2);
    const TileShorts low = edge & (lo + (kLowPercent * range + 50) / 100);
    const TileShorts drop = (kSlopePercent * range + 50) / 100;
    const int x = t * kThresholdTilePx;
    const TileBytes middle8 = __builtin_convertvector(middle, TileBytes);
    std::uint64_t any;
    std::memcpy(&any, &middle8, sizeof any);
    row.has_edge[static_cast<std::size_t>(x / kLanes)] = any != 0;
    spread(middle8, &row.middle[static_cast<std::size_t>(x)]);
    // Where middle is 0 no pixel is dark, whatever the other two say.
    if (any == 0) continue;
    spread(__builtin_convertvector(low, TileBytes), &row.low[static_cast<std::size_t>(x)]);
    spread(__builtin_convertvector(drop, TileBytes), &row.drop[static_cast<std::size_t>(x)]);
  }
  const int tiles = (width + kThresholdTilePx - 1) / kThresholdTilePx;
  for (; t < tiles; ++t) {
    const TileValues values = tile_values(mins[t], maxs[t], min_contrast_grey);
    const int x0 = t * kThresholdTilePx;
    const int x1 = std::min(width, x0 + kThresholdTilePx);
    std::fill(row.middle.begin() + x0, row.middle.begin() + x1, values.middle);
    std::fill(row.low.begin() + x0, row.low.begin() + x1, values.low);
    std::fill(row.drop.begin() + x0, row.drop.begin() + x1, values.drop);
    row.has_edge[static_cast<std::size_t>(x0 / kLanes)] |= values.middle != 0;
  }
}

// The mask of one row (threshold.h). `padded` is the row with kSlopeReachPx copies of its end
// pixels before and after it (the neighbours of its end pixels, clamped to the row); `above` and
// `below` the rows kSlopeReachPx away. 32 pixels at a time in byte lanes, where the slope test
// min < p - d is min < p - min(p, d) (never true for p <= d, as in integers) and the valley test
// max > p + d is max > p + min(d, 255 - p) (never true when p + d > 255). Runs of 32 pixels with no
// edge nearby are 0 without a look at their pixels.
WAYMARK_SIMD_CLONES void classify_row(const std::uint8_t* __restrict padded,
                                      const std::uint8_t* __restrict above,
                                      const std::uint8_t* __restrict below, const TileRow& tiles,
                                      int width, std::uint8_t* __restrict out) {
  const std::uint8_t* const middle = tiles.middle.data();
  const std::uint8_t* const low = tiles.low.data();
  const std::uint8_t* const drop = tiles.drop.data();
  if (width >= kLanes) {
    for (int x = 0;; x += kLanes) {
      // The last, partial 32 pixels: the last 32 of the row, classified again in part.
      x = std::min(x, width - kLanes);
      const bool aligned = x % kLanes == 0;
      if (aligned && !tiles.has_edge[static_cast<std::size_t>(x / kLanes)]) {
        std::memset(out + x, 0, kLanes);
      } else {
        Bytes p, left, right, up, down, mid, lo, d;
        std::memcpy(&p, padded + x + kSlopeReachPx, sizeof p);
        std::memcpy(&left, padded + x, sizeof left);
        std::memcpy(&right, padded + x + 2 * kSlopeReachPx, sizeof right);
        std::memcpy(&up, above + x, sizeof up);
        std::memcpy(&down, below + x, sizeof down);
        std::memcpy(&mid, middle + x, sizeof mid);
        std::memcpy(&lo, low + x, sizeof lo);
        std::memcpy(&d, drop + x, sizeof d);
        const Bytes across = left < right ? left : right;
        const Bytes along = up < down ? up : down;
        const Bytes darker = across < along ? across : along;
        const Bytes brighter = across < along ? along : across;
        const Bytes p_minus_d = p - (p < d ? p : d);
        const Bytes p_plus_d = p + (d < ~p ? d : ~p);
        const auto dark = (p < mid) & ((p < lo) | (darker < p_minus_d) | (brighter > p_plus_d));
        std::memcpy(out + x, &dark, sizeof dark);
      }
      if (x + kLanes == width) return;
    }
  }
  for (int x = 0; x < width; ++x) {
    const int p = padded[x + kSlopeReachPx];
    const int d = drop[x];
    const int across = std::min(padded[x], padded[x + 2 * kSlopeReachPx]);
    const int along = std::min(above[x], below[x]);
    const bool slope = std::min(across, along) < p - d;
    const bool valley = across > p + d || along > p + d;
    out[x] = p < middle[x] && (p < low[x] || slope || valley) ? 255 : 0;
  }
}

}  // namespace

cv::Mat dark_mask(const cv::Mat& gray, int min_contrast_grey) {
  if (gray.empty()) return cv::Mat(gray.rows, gray.cols, CV_8UC1);
  const int width = gray.cols;
  const int height = gray.rows;
  const int tiles_x = (width + kThresholdTilePx - 1) / kThresholdTilePx;
  const int tiles_y = (height + kThresholdTilePx - 1) / kThresholdTilePx;
  // Every tile's own min and max first: a pixel row's threshold needs the rows of tiles above
  // and below its own.
  TileGrid grid(tiles_x, tiles_y);
  for (int ty = 0; ty < tiles_y; ++ty) {
    const int y0 = ty * kThresholdTilePx;
    const int last = std::min(height - 1, y0 + kThresholdTilePx - 1);
    auto row = [&](int y) { return gray.ptr<std::uint8_t>(std::min(y, last)); };
    tile_ranges(row(y0), row(y0 + 1), row(y0 + 2), row(y0 + 3), width, grid.min_row(ty),
                grid.max_row(ty));
    grid.pad_row(ty);
  }

  cv::Mat mask(height, width, CV_8UC1);
  const auto row_bytes = static_cast<std::size_t>(width);
  TileRow tiles{std::vector<std::uint8_t>(row_bytes), std::vector<std::uint8_t>(row_bytes),
                std::vector<std::uint8_t>(row_bytes),
                std::vector<std::uint8_t>(row_bytes / kLanes + 1)};
  std::vector<std::uint8_t> padded(row_bytes + 2 * kSlopeReachPx);
  const std::size_t tile_bytes = (row_bytes + kThresholdTilePx - 1) / kThresholdTilePx;
  std::vector<std::uint8_t> column_min(tile_bytes + 2);
  std::vector<std::uint8_t> column_max(tile_bytes + 2);
  std::vector<std::uint8_t> mins(tile_bytes);
  std::vector<std::uint8_t> maxs(tile_bytes);
  // Then row by row: the threshold values once per row of tiles, and the pixels, read with their
  // neighbours 2 px away (the row's own padded to give its end pixels clamped ones).
  for (int y = 0; y < height; ++y) {
    if (y % kThresholdTilePx == 0) {
      neighbourhood_ranges(grid, y / kThresholdTilePx, column_min.data(), column_max.data(),
                           mins.data(), maxs.data());
      spread_tiles(mins.data(), maxs.data(), width, min_contrast_grey, tiles);
    }
    const std::uint8_t* in = gray.ptr<std::uint8_t>(y);
    std::memcpy(padded.data() + kSlopeReachPx, in, row_bytes);
    for (int k = 0; k < kSlopeReachPx; ++k) {
      padded[static_cast<std::size_t>(k)] = in[0];
      padded[row_bytes + kSlopeReachPx + static_cast<std::size_t>(k)] = in[width - 1];
    }
    classify_row(padded.data(), gray.ptr<std::uint8_t>(std::max(0, y - kSlopeReachPx)),
                 gray.ptr<std::uint8_t>(std::min(height - 1, y + kSlopeReachPx)), tiles, width,
                 mask.ptr<std::uint8_t>(y));
  }
  return mask;
}

}  // namespace waymark::internal
