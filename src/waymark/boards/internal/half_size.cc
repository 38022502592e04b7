#include <waymark/boards/internal/half_size.h>

#include <cstdint>

#include <waymark/core/simd_clones.h>

namespace waymark::internal {
namespace {

constexpr int kLanes = 16;
// Sixteen 16-bit lanes (GCC/Clang vector extension), each holding two neighbouring pixels.
typedef std::uint16_t Pairs __attribute__((vector_size(2 * kLanes)));
typedef std::uint8_t Bytes __attribute__((vector_size(kLanes)));

// out[x] = (top[2x] + top[2x+1] + bottom[2x] + bottom[2x+1] + 2) / 4 for x in [0, width): sixteen
// at a time, a lane's two bytes added as its low and high half, then one by one.
WAYMARK_SIMD_CLONES void half_row(const std::uint8_t* top, const std::uint8_t* bottom, int width,
                                  std::uint8_t* out) {
  int x = 0;
  for (; x + kLanes <= width; x += kLanes) {
    Pairs t, b;
    __builtin_memcpy(&t, top + 2 * x, sizeof t);
    __builtin_memcpy(&b, bottom + 2 * x, sizeof b);
    const Pairs sum = (t & 0xff) + (t >> 8) + (b & 0xff) + (b >> 8) + 2;
    const Bytes mean = __builtin_convertvector(sum >> 2, Bytes);
    __builtin_memcpy(out + x, &mean, sizeof mean);
  }
  for (; x < width; ++x) {
    const int sum = top[2 * x] + top[2 * x + 1] + bottom[2 * x] + bottom[2 * x + 1];
    out[x] = static_cast<std::uint8_t>((sum + 2) >> 2);
  }
}

}  // namespace

void half_size(const GrayImageView& image, cv::Mat& out) {
  const int width = image.width / 2, height = image.height / 2;
  if (width == 0 || height == 0) {
    out.release();
    return;
  }
  out.create(height, width, CV_8UC1);
  for (int y = 0; y < height; ++y) {
    half_row(image.row(2 * y), image.row(2 * y + 1), width, out.ptr(y));
  }
}

}  // namespace waymark::internal
