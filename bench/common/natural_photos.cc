#include "natural_photos.h"

#include <algorithm>
#include <cmath>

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

}  // namespace waymark::bench
