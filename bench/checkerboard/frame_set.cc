#include "frame_set.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <waymark/core/camera.h>
#include <waymark/core/error.h>
#include <waymark/core/rigid3.h>
#include <waymark/sim/renderer.h>
#include <waymark/sim/scene.h>

#include "scoring.h"

namespace waymark::bench {
namespace {

constexpr double kHorizontalFovDeg = 70.0;
constexpr double kMinDistanceM = 0.3;
constexpr double kMaxDistanceM = 3.0;
constexpr double kMaxTiltDeg = 60.0;
constexpr int kPrintPxPerSquare = 10;  // texture resolution; nearest sampling keeps edges exact
constexpr int kPosesPerDistance = 50;  // placements tried before a new distance/tilt is drawn
constexpr const char* kPhotoDir = "/usr/share/doc/opencv-doc/examples/data";

double deg_to_rad(double deg) { return deg * std::numbers::pi / 180.0; }

// Decorrelates nearby seeds (seed + i) so every frame draws an independent stream.
std::uint64_t mix_seed(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

class Draw {
 public:
  explicit Draw(std::uint64_t seed) : rng_(seed) {}
  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }
  bool chance(double p) { return uniform(0, 1) < p; }
  std::uint64_t bits() { return rng_(); }

 private:
  std::mt19937_64 rng_;
};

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

// Lighting, blur, noise and compression varied as a camera meets them; applied alike to frames
// with and without a board so neither set is easier in that respect.
void draw_conditions(Draw& draw, int width_px, int height_px, Scene& scene) {
  Lighting& light = scene.lighting;
  light.gain = draw.uniform(0.6, 1.2);
  light.offset_grey = draw.uniform(-20, 30);
  light.gradient = Eigen::Vector2d(draw.uniform(-0.5, 0.5), draw.uniform(-0.5, 0.5));
  light.contrast = draw.chance(0.2) ? draw.uniform(0.3, 0.6) : draw.uniform(0.8, 1.0);
  if (draw.chance(0.2)) {
    light.specular_centre_px =
        Eigen::Vector2d(draw.uniform(0, width_px - 1), draw.uniform(0, height_px - 1));
    // Peaks up to 160 grey levels saturate the paper but leave the ink distinguishable: a
    // brighter spot would erase the corners themselves, and no finder could be asked for them.
    light.specular_radius_px = draw.uniform(0.03, 0.15) * width_px;
    light.specular_peak_grey = draw.uniform(40, 160);
  }
  if (draw.chance(0.5)) scene.blur.gaussian_sigma_px = draw.uniform(0.3, 1.5);
  if (draw.chance(0.15)) {
    scene.blur.motion_length_px = draw.uniform(1, 5);
    scene.blur.motion_angle_deg = draw.uniform(0, 180);
  }
  scene.noise_sigma_grey = draw.uniform(0, 6);
  if (draw.chance(0.2)) scene.jpeg_quality = static_cast<int>(draw.uniform(60, 95));
}

void draw_background(Draw& draw, const std::vector<cv::Mat>& photos, Background& background) {
  const double pick = draw.uniform(0, 1);
  if (pick < 0.3 && !photos.empty()) {
    background.kind = Background::Kind::kImage;
    background.image = photos[draw.bits() % photos.size()];
  } else if (pick < 0.8) {
    background.kind = Background::Kind::kTexture;
    background.texture_seed = draw.bits();
    background.grey = draw.uniform(80, 180);
  } else {
    background.kind = Background::Kind::kUniform;
    background.grey = draw.uniform(60, 200);
  }
}

// Board facing the camera (its z toward the camera, its y up in the image), then turned in its
// plane by `spin` and tilted by `tilt` about an axis in its plane at angle `axis`.
Eigen::Quaterniond board_rotation(double spin_rad, double tilt_rad, double axis_rad) {
  const Eigen::Quaterniond facing(Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()));
  const Eigen::Vector3d tilt_axis(std::cos(axis_rad), std::sin(axis_rad), 0);
  return facing * Eigen::AngleAxisd(tilt_rad, tilt_axis) *
         Eigen::AngleAxisd(spin_rad, Eigen::Vector3d::UnitZ());
}

// Whether the whole checkered area (the inner corners pushed out by one square) projects inside
// the image; the white margin may be cut, as happens when a board fills the view.
bool checkered_area_in_view(const Camera& camera, const Checkerboard& board,
                            const Rigid3& camera_from_board) {
  const double half_w = 0.5 * (board.grid().cols + 1) * board.square_m();
  const double half_h = 0.5 * (board.grid().rows + 1) * board.square_m();
  for (const Eigen::Vector3d& corner :
       {Eigen::Vector3d(-half_w, -half_h, 0), Eigen::Vector3d(half_w, -half_h, 0),
        Eigen::Vector3d(half_w, half_h, 0), Eigen::Vector3d(-half_w, half_h, 0)}) {
    const std::optional<Eigen::Vector2d> px = camera.project(camera_from_board * corner);
    if (!px || px->x() < 0 || px->y() < 0 || px->x() > camera.width_px() - 1 ||
        px->y() > camera.height_px() - 1) {
      return false;
    }
  }
  return true;
}

struct Placement {
  Rigid3 camera_from_board;
  double distance_m = 0;
  double tilt_deg = 0;
};

Placement draw_placement(Draw& draw, const Camera& camera, const Checkerboard& board) {
  while (true) {
    const double distance_m =
        std::exp(draw.uniform(std::log(kMinDistanceM), std::log(kMaxDistanceM)));
    const double tilt_deg = draw.uniform(0, kMaxTiltDeg);
    for (int attempt = 0; attempt < kPosesPerDistance; ++attempt) {
      const Eigen::Vector2d centre_px(draw.uniform(0, camera.width_px() - 1),
                                      draw.uniform(0, camera.height_px() - 1));
      const Eigen::Vector3d ray = camera.ray(centre_px);
      const Eigen::Quaterniond rotation = board_rotation(
          deg_to_rad(draw.uniform(0, 360)), deg_to_rad(tilt_deg), deg_to_rad(draw.uniform(0, 360)));
      const Rigid3 camera_from_board(rotation, ray * (distance_m / ray.z()));
      if (checkered_area_in_view(camera, board, camera_from_board)) {
        return {camera_from_board, distance_m, tilt_deg};
      }
    }
  }
}

std::vector<cv::Mat> load_backgrounds(const std::vector<std::filesystem::path>& photos) {
  std::vector<cv::Mat> images;
  for (const std::filesystem::path& path : photos) images.push_back(load_gray(path));
  return images;
}

}  // namespace

std::vector<Frame> render_board_frames(const BoardSetSpec& spec,
                                       const std::vector<std::filesystem::path>& photos) {
  const Camera camera =
      Camera::from_horizontal_fov_deg(kHorizontalFovDeg, spec.width_px, spec.height_px);
  const Checkerboard board(spec.grid, spec.square_m);
  const TargetPrint print = board.print(kPrintPxPerSquare);
  const std::vector<cv::Mat> backgrounds = load_backgrounds(photos);
  std::vector<Frame> frames;
  for (int i = 0; i < spec.count; ++i) {
    const std::uint64_t frame_seed = mix_seed(spec.seed + static_cast<std::uint64_t>(i));
    Draw draw(frame_seed);
    Scene scene;
    scene.camera = camera;
    const Placement placement = draw_placement(draw, camera, board);
    scene.targets.push_back({"board", print, placement.camera_from_board});
    draw_background(draw, backgrounds, scene.background);
    draw_conditions(draw, spec.width_px, spec.height_px, scene);
    RenderedImage rendered = render(scene, draw.bits());

    Frame frame;
    frame.gray = rendered.gray;
    frame.truth_px = rendered.truth.front().keypoints_px;
    frame.min_square_px = min_square_side_px(spec.grid, frame.truth_px);
    std::ostringstream source;
    source << "render #" << i << " d=" << placement.distance_m << "m tilt=" << placement.tilt_deg
           << "deg";
    frame.source = source.str();
    frames.push_back(std::move(frame));
  }
  return frames;
}

std::vector<Frame> make_empty_frames(int width_px, int height_px, int rendered_count,
                                     const std::vector<std::filesystem::path>& photos,
                                     std::uint64_t seed) {
  std::vector<Frame> frames;
  const Camera camera = Camera::from_horizontal_fov_deg(kHorizontalFovDeg, width_px, height_px);
  for (int i = 0; i < rendered_count; ++i) {
    Draw draw(mix_seed(seed + static_cast<std::uint64_t>(i)));
    Scene scene;
    scene.camera = camera;
    scene.background.kind = Background::Kind::kTexture;
    scene.background.texture_seed = draw.bits();
    scene.background.grey = draw.uniform(80, 180);
    draw_conditions(draw, width_px, height_px, scene);
    Frame frame;
    frame.gray = render(scene, draw.bits()).gray;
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
