#pragma once
// The image a detector fuzzer feeds: width, height and row padding from the input's header
// bytes, the pixels from its payload. Sizes stay at most kMaxSide so that each run takes
// milliseconds and the fuzzer tries many inputs.

#include <cstddef>
#include <cstdint>
#include <vector>

#include <waymark/core/image_view.h>

#include "fuzz_input.h"

namespace waymark::fuzz {

inline constexpr int kMaxSide = 256;

class FuzzImage {
 public:
  // Takes three header bytes (width, height, row padding) and the whole payload. The payload
  // fills the rows left to right, top to bottom, and is repeated when it is shorter than the
  // image (an empty one gives black), so a small input still makes a textured image. Padding
  // bytes after each row are 0x5a, which a detector reading past a row's end would take in.
  explicit FuzzImage(FuzzInput& input) {
    width_ = input.in_range(1, kMaxSide);
    height_ = input.in_range(1, kMaxSide);
    stride_ = width_ + input.in_range(0, 3);
    const auto pixels = input.rest();
    bytes_.assign(static_cast<std::size_t>(stride_) * height_, 0x5a);
    std::size_t next = 0;
    for (int y = 0; y < height_; ++y) {
      std::uint8_t* row = bytes_.data() + static_cast<std::size_t>(y) * stride_;
      for (int x = 0; x < width_; ++x) {
        row[x] = pixels.empty() ? 0 : pixels[next++ % pixels.size()];
      }
    }
  }

  GrayImageView view() const { return GrayImageView{bytes_.data(), width_, height_, stride_}; }

 private:
  int width_ = 0;
  int height_ = 0;
  std::ptrdiff_t stride_ = 0;
  std::vector<std::uint8_t> bytes_;
};

}  // namespace waymark::fuzz
