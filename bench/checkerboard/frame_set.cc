#include "frame_set.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <waymark/core/error.h>
#include <waymark/sim/checkerboard_views.h>

namespace waymark::bench {
namespace {

constexpr const char* kPhotoDir = "/usr/share/doc/opencv-doc/examples/data";

// Grey image scaled to cover width x height and centre-cropped (keeps the aspect ratio).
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

cv::Mat load_gray(const std::filesystem::path& path) {
  cv::Mat gray = cv::imread(path.string(), cv::IMREAD_GRAYSCALE);
  if (gray.empty()) {
    throw IoError("cannot read the photo " + path.string() +
                  "; install opencv-doc with scripts/setup.sh");
  }
  return gray;
}

CheckerboardViewSpec view_spec(const CheckerboardGrid& grid, double square_m, int width_px,
                               int height_px) {
  CheckerboardViewSpec spec;
  spec.grid = grid;
  spec.square_m = square_m;
  spec.width_px = width_px;
  spec.height_px = height_px;
  spec.conditions = CheckerboardViewSpec::Conditions::kVaried;
  return spec;
}

}  // namespace

std::vector<Frame> render_board_frames(const BoardSetSpec& spec,
                                       const std::vector<std::filesystem::path>& photos) {
  CheckerboardViewSpec views = view_spec(spec.grid, spec.square_m, spec.width_px, spec.height_px);
  for (const std::filesystem::path& path : photos)
    views.background_photos.push_back(load_gray(path));
  std::vector<Frame> frames;
  for (int i = 0; i < spec.count; ++i) {
    CheckerboardView view =
        random_checkerboard_view(views, spec.seed + static_cast<std::uint64_t>(i));
    Frame frame;
    frame.gray = view.rendered.gray;
    frame.truth_px = view.rendered.truth.front().keypoints_px;
    frame.min_square_px = view.min_square_px;
    std::ostringstream source;
    source << "render #" << i << " d=" << view.distance_m << "m tilt=" << view.tilt_deg << "deg";
    frame.source = source.str();
    frames.push_back(std::move(frame));
  }
  return frames;
}

std::vector<Frame> make_empty_frames(int width_px, int height_px, int rendered_count,
                                     const std::vector<std::filesystem::path>& photos,
                                     std::uint64_t seed) {
  const CheckerboardViewSpec views = view_spec(CheckerboardGrid{9, 6}, 0.025, width_px, height_px);
  std::vector<Frame> frames;
  for (int i = 0; i < rendered_count; ++i) {
    Frame frame;
    frame.gray = random_empty_view(views, seed + static_cast<std::uint64_t>(i));
    frame.source = "rendered clutter #" + std::to_string(i);
    frames.push_back(std::move(frame));
  }
  for (const std::filesystem::path& path : photos) {
    Frame frame;
    frame.gray = cover_crop(load_gray(path), width_px, height_px);
    frame.source = path.filename().string();
    frames.push_back(std::move(frame));
  }
  return frames;
}

std::vector<std::filesystem::path> natural_photos() {
  static constexpr const char* kNames[] = {
      "baboon.jpg",    "fruits.jpg",       "building.jpg",     "home.jpg",
      "messi5.jpg",    "starry_night.jpg", "HappyFish.jpg",    "apple.jpg",
      "butterfly.jpg", "orange.jpg",       "aero1.jpg",        "leuvenA.jpg",
      "graf1.png",     "stuff.jpg",        "box_in_scene.png", "rubberwhale1.png"};
  std::vector<std::filesystem::path> paths;
  for (const char* name : kNames) {
    const std::filesystem::path path = std::filesystem::path(kPhotoDir) / name;
    if (!std::filesystem::exists(path)) {
      throw IoError("missing the photo " + path.string() +
                    "; install opencv-doc with scripts/setup.sh");
    }
    paths.push_back(path);
  }
  return paths;
}

}  // namespace waymark::bench
