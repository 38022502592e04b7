#include "natural_photos.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <waymark/core/error.h>

namespace waymark::bench {

std::vector<NaturalPhoto> natural_photos() {
  static constexpr const char* kDir = "/usr/share/doc/opencv-doc/examples/data/";
  static constexpr const char* kNames[] = {
      "baboon.jpg",    "fruits.jpg",       "building.jpg",     "home.jpg",
      "messi5.jpg",    "starry_night.jpg", "HappyFish.jpg",    "apple.jpg",
      "butterfly.jpg", "orange.jpg",       "aero1.jpg",        "leuvenA.jpg",
      "graf1.png",     "stuff.jpg",        "box_in_scene.png", "rubberwhale1.png"};
  std::vector<NaturalPhoto> photos;
  for (const char* name : kNames) {
    const std::string path = std::string(kDir) + name;
    cv::Mat gray = cv::imread(path, cv::IMREAD_GRAYSCALE);
    if (gray.empty()) {
      throw IoError("cannot read the photo " + path + "; install opencv-doc with scripts/setup.sh");
    }
    photos.push_back({name, std::move(gray)});
  }
  return photos;
}

cv::Mat cover_crop(const cv::Mat& gray, int width_px, int height_px) {
  const double scale = std::max(static_cast<double>(width_px) / gray.cols,
                                static_cast<double>(height_px) / gray.rows);
  cv::Mat scaled;
  const int w = std::max(width_px, static_cast<int>(std::lround(gray.cols * scale)));
  const int h = std::max(height_px, static_cast<int>(std::lround(gray.rows * scale)));
  cv::resize(gray, scaled, cv::Size(w, h), 0, 0, scale < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
  const cv::Rect crop((w - width_px) / 2, (h - height_px) / 2, width_px, height_px);
  return scaled(crop).clone();
}

cv::Mat native_scale(const cv::Mat& gray, int width_px, int height_px) {
  // Index i of the frame reads photo index i + offset, reflected at the photo's edges (period 2n:
  // 0..n-1 forward, then n-1..0), which crops and mirror-tiles alike.
  const auto source = [](int i, int offset, int n) {
    const int p = ((i + offset) % (2 * n) + 2 * n) % (2 * n);
    return p < n ? p : 2 * n - 1 - p;
  };
  const int dx = (gray.cols - width_px) / 2;
  const int dy = (gray.rows - height_px) / 2;
  std::vector<int> columns(static_cast<std::size_t>(width_px));
  for (int x = 0; x < width_px; ++x)
    columns[static_cast<std::size_t>(x)] = source(x, dx, gray.cols);
  cv::Mat out(height_px, width_px, CV_8UC1);
  for (int y = 0; y < height_px; ++y) {
    const std::uint8_t* in = gray.ptr<std::uint8_t>(source(y, dy, gray.rows));
    std::uint8_t* row = out.ptr<std::uint8_t>(y);
    for (int x = 0; x < width_px; ++x) row[x] = in[columns[static_cast<std::size_t>(x)]];
  }
  return out;
}

}  // namespace waymark::bench
