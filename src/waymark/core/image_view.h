#pragma once
// A non-owning view of an 8-bit grayscale image, so detectors need neither OpenCV nor a copy.

#include <cstddef>
#include <cstdint>

#include <opencv2/core/mat.hpp>

#include <waymark/core/error.h>

namespace waymark {

// The largest image waymark reads or renders, in pixels: 100 MP, above today's largest camera
// sensors (about 60 MP in phones and machine-vision cameras, 150 MP in medium format). Beyond
// it the working buffers of detection would take gigabytes; such an input is refused with a
// message rather than ending in an out-of-memory failure.
inline constexpr double kMaxImagePixels = 100e6;

struct GrayImageView {
  const std::uint8_t* data = nullptr;
  int width = 0;
  int height = 0;
  std::ptrdiff_t stride_bytes = 0;  // bytes from one row to the next (>= width)

  const std::uint8_t* row(int y) const { return data + y * stride_bytes; }
  std::uint8_t at(int x, int y) const { return row(y)[x]; }
  bool empty() const { return data == nullptr || width <= 0 || height <= 0; }
};

// Views a CV_8UC1 matrix; throws InvalidArgument for any other type. The matrix must outlive
// the view.
inline GrayImageView view_of(const cv::Mat& gray) {
  if (gray.type() != CV_8UC1) {
    throw InvalidArgument("expected an 8-bit single-channel (grayscale) image, got OpenCV type " +
                          std::to_string(gray.type()));
  }
  return GrayImageView{gray.data, gray.cols, gray.rows, static_cast<std::ptrdiff_t>(gray.step[0])};
}

}  // namespace waymark
