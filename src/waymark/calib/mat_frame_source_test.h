#pragma once
// Test helper (not installed): a FrameSource that plays images held in memory, so tests of the
// image pipeline need no files.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core/mat.hpp>

#include <waymark/io/frame_source.h>

namespace waymark::test {

class MatFrameSource : public FrameSource {
 public:
  // Gray (CV_8UC1) images; frame k is named "frame<k>.png".
  explicit MatFrameSource(std::vector<cv::Mat> images) : images_(std::move(images)) {}

  std::optional<Frame> next() override {
    if (next_ >= images_.size()) return std::nullopt;
    Frame frame;
    frame.image = images_[next_];
    frame.gray = images_[next_];
    frame.index = static_cast<int>(next_);
    frame.time_s = next_ / 30.0;
    frame.source = "frame" + std::to_string(next_) + ".png";
    ++next_;
    return frame;
  }

 private:
  std::vector<cv::Mat> images_;
  std::size_t next_ = 0;
};

}  // namespace waymark::test
