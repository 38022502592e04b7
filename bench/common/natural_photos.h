#pragma once
// The natural photos the benchmarks use: as backgrounds behind rendered targets and, on their own,
// as frames in which nothing may be found. They are OpenCV's sample photos (Debian's opencv-doc,
// installed by scripts/setup.sh) that show neither a checkerboard nor a marker.

#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace waymark::bench {

struct NaturalPhoto {
  std::string name;  // file name, e.g. "baboon.jpg"
  cv::Mat gray;      // CV_8UC1, the photo's own size
};

// All of them, in a fixed order. Throws IoError naming the file when one cannot be read.
std::vector<NaturalPhoto> natural_photos();

// The photo scaled to cover width x height and centre-cropped (the aspect ratio is kept). Scaled
// up, it is soft, with large structures, as a phone's wallpaper of a small photo.
cv::Mat cover_crop(const cv::Mat& gray, int width_px, int height_px);

// The photo at its own pixel scale, centred on width x height: cropped where it is larger and,
// where it is smaller, continued by mirror images of itself (no seams), so its texture keeps its
// native frequency at any frame size.
cv::Mat native_scale(const cv::Mat& gray, int width_px, int height_px);

}  // namespace waymark::bench
