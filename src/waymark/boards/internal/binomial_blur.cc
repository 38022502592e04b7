#include <waymark/boards/internal/binomial_blur.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <vector>

#include <waymark/core/simd_clones.h>

namespace waymark::internal {
namespace {

// Reflect-101 index into [0, size): -1 -> 1, size -> size - 2.
int reflect(int i, int size) {
  if (i < 0) return -i;
  if (i >= size) return 2 * size - 2 - i;
  return i;
}

// out[x] = p[x] + 4 p[x+1] + 6 p[x+2] + 4 p[x+3] + p[x+4] for x in [0, width), where p is the
// row padded by two reflected pixels on each side.
WAYMARK_SIMD_CLONES void horizontal_pass(const std::uint8_t* padded, int width,
                                         std::uint16_t* out) {
  for (int x = 0; x < width; ++x) {
    const int a = padded[x] + padded[x + 4];
    const int b = padded[x + 1] + padded[x + 3];
    out[x] = static_cast<std::uint16_t>(a + 4 * b + 6 * padded[x + 2]);
  }
}

// The same taps down five rows of horizontal sums, rounded and scaled by 1/256. The largest sum,
// 16 * 16 * 255 + 128, fits in 16 bits.
WAYMARK_SIMD_CLONES void vertical_pass(const std::uint16_t* r0, const std::uint16_t* r1,
                                       const std::uint16_t* r2, const std::uint16_t* r3,
                                       const std::uint16_t* r4, int width, std::uint8_t* out) {
  for (int x = 0; x < width; ++x) {
    const std::uint16_t sum =
        static_cast<std::uint16_t>(r0[x] + r4[x] + 4 * (r1[x] + r3[x]) + 6 * r2[x] + 128);
    out[x] = static_cast<std::uint8_t>(sum >> 8);
  }
}

}  // namespace

void binomial_blur5(const GrayImageView& image, cv::Mat& out) {
  out.create(image.height, image.width, CV_8UC1);
  const int width = image.width, height = image.height;
  if (width < 3 || height < 3) {
    for (int y = 0; y < height; ++y) std::memcpy(out.ptr(y), image.row(y), width);
    return;
  }
  const std::size_t w = static_cast<std::size_t>(width);
  std::vector<std::uint8_t> padded(w + 4);
  // Horizontal sums of five rows at a time, kept in a ring indexed by image row modulo 5.
  std::vector<std::uint16_t> sums(5 * w);
  auto sums_of = [&](int y) { return sums.data() + static_cast<std::size_t>(y % 5) * w; };
  auto sum_row = [&](int y) {
    const std::uint8_t* row = image.row(y);
    std::memcpy(padded.data() + 2, row, w);
    padded[0] = row[reflect(-2, width)];
    padded[1] = row[reflect(-1, width)];
    padded[w + 2] = row[reflect(width, width)];
    padded[w + 3] = row[reflect(width + 1, width)];
    horizontal_pass(padded.data(), width, sums_of(y));
  };
  // Rows 0..2 first; then each output row y needs input rows y-2..y+2 (reflected at the ends),
  // and input row y+2 is summed just before it is first needed.
  for (int y = 0; y < std::min(3, height); ++y) sum_row(y);
  for (int y = 0; y < height; ++y) {
    if (y + 2 < height && y + 2 >= 3) sum_row(y + 2);
    vertical_pass(sums_of(reflect(y - 2, height)), sums_of(reflect(y - 1, height)), sums_of(y),
                  sums_of(reflect(y + 1, height)), sums_of(reflect(y + 2, height)), width,
                  out.ptr(y));
  }
}

}  // namespace waymark::internal
