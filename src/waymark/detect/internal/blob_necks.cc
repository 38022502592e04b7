#include <waymark/detect/internal/blob_necks.h>

#include <algorithm>
#include <cstdint>

#include <opencv2/imgproc.hpp>

namespace waymark::internal {
namespace {

// A ridge is brighter than the pixels kRidgeReachPx away on either side by kRidgeDropPercent of
// the grey range over the blob's box: the reach of the mask's slope test (threshold.cc), so that
// what the mask took for a slope on both sides is found again; the box's range is about twice a
// 12 px neighbourhood's, whose 15 % the mask's slope test takes.
constexpr int kRidgeReachPx = 2;
constexpr int kRidgeDropPercent = 8;

// The blob's own pixels in its box with a 1 px frame: its 8-connected component, without the
// other blobs' pixels that lie inside its box.
cv::Mat own_pixels(const cv::Mat& mask, const Blob& blob, cv::Point origin) {
  const cv::Rect box(blob.min_x, blob.min_y, blob.max_x - blob.min_x + 1,
                     blob.max_y - blob.min_y + 1);
  cv::Mat framed = cv::Mat::zeros(box.height + 2, box.width + 2, CV_8UC1);
  mask(box).copyTo(framed(cv::Rect(1, 1, box.width, box.height)));
  constexpr int kOwn = 128;
  cv::floodFill(framed, blob.trace_start - origin, cv::Scalar(kOwn), nullptr, cv::Scalar(0),
                cv::Scalar(0), 8);
  return framed == kOwn;
}

// Unsets the pixels of `own` (framed at `origin` in `gray`) that lie on a light ridge of `gray`.
void unset_ridges(const cv::Mat& gray, cv::Point origin, cv::Mat& own) {
  const cv::Rect box =
      cv::Rect(origin.x, origin.y, own.cols, own.rows) & cv::Rect(0, 0, gray.cols, gray.rows);
  double lo = 0;
  double hi = 0;
  cv::minMaxLoc(gray(box), &lo, &hi);
  const int drop = static_cast<int>((kRidgeDropPercent * (hi - lo) + 50) / 100);
  auto grey = [&](int x, int y) {
    return int{
        gray.at<std::uint8_t>(std::clamp(y, 0, gray.rows - 1), std::clamp(x, 0, gray.cols - 1))};
  };
  for (int r = 1; r + 1 < own.rows; ++r) {
    std::uint8_t* row = own.ptr<std::uint8_t>(r);
    for (int c = 1; c + 1 < own.cols; ++c) {
      if (!row[c]) continue;
      const int x = origin.x + c;
      const int y = origin.y + r;
      const int top = grey(x, y) - drop;
      const bool across = grey(x - kRidgeReachPx, y) < top && grey(x + kRidgeReachPx, y) < top;
      const bool along = grey(x, y - kRidgeReachPx) < top && grey(x, y + kRidgeReachPx) < top;
      if (across || along) row[c] = 0;
    }
  }
}

// Unsets every pixel of `own` that is linked to the next row only diagonally, so that an
// 8-connected labelling parts what touches only at a corner.
void unset_diagonal_links(cv::Mat& own) {
  for (int r = 1; r + 1 < own.rows; ++r) {
    std::uint8_t* row = own.ptr<std::uint8_t>(r);
    const std::uint8_t* below = own.ptr<std::uint8_t>(r + 1);
    for (int c = 1; c + 1 < own.cols; ++c) {
      if (!row[c] || below[c]) continue;
      if ((below[c + 1] && !row[c + 1]) || (below[c - 1] && !row[c - 1])) row[c] = 0;
    }
  }
}

}  // namespace

cv::Mat cut_blob_at_necks(const cv::Mat& gray, const cv::Mat& mask, const Blob& blob,
                          cv::Point& origin) {
  origin = cv::Point(blob.min_x - 1, blob.min_y - 1);
  cv::Mat own = own_pixels(mask, blob, origin);
  unset_ridges(gray, origin, own);
  unset_diagonal_links(own);
  return own;
}

}  // namespace waymark::internal
