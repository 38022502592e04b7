#include "buckets.h"

#include <utility>

namespace waymark::bench {
namespace {

struct Resolution {
  int width_px;
  int height_px;
};

constexpr Resolution kVga{640, 480};
constexpr Resolution kHd{1280, 720};
constexpr Resolution kFullHd{1920, 1080};

// Clean light, a cluttered or natural background and mild sensor noise: the baseline that each
// bucket changes in one way.
MarkerViewSpec base_views(Resolution resolution) {
  MarkerViewSpec views;
  views.width_px = resolution.width_px;
  views.height_px = resolution.height_px;
  views.conditions = MarkerViewSpec::Conditions::kClean;
  views.background = MarkerViewSpec::BackgroundKind::kMixed;
  views.stressors.noise_sigma_grey = 1.5;
  views.min_side_px = 40;
  views.max_side_px = 80;
  views.max_tilt_deg = 30;
  views.markers_per_image = 4;
  return views;
}

}  // namespace

std::string mode_name(Mode mode) {
  switch (mode) {
    case Mode::kFull:
      return "full";
    case Mode::kQuick:
      return "quick";
    default:
      return "smoke";
  }
}

std::vector<BucketSpec> bucket_specs(Mode mode, std::uint64_t seed) {
  std::vector<BucketSpec> specs;
  const bool full = mode == Mode::kFull;
  const int frames = full ? 10 : 4;
  const std::vector<Resolution> size_resolutions =
      full ? std::vector<Resolution>{kVga, kHd, kFullHd} : std::vector<Resolution>{kVga};
  const Resolution other = full ? kHd : kVga;
  const auto add = [&](std::string name, const MarkerViewSpec& views, int count, bool empty = false,
                       int photo_frames = 0) {
    BucketSpec spec;
    spec.name = std::move(name);
    spec.views = views;
    spec.frames = count;
    spec.empty = empty;
    spec.photo_frames = photo_frames;
    specs.push_back(std::move(spec));
  };

  if (mode == Mode::kSmoke) {
    MarkerViewSpec views = base_views({320, 240});
    views.markers_per_image = 2;
    add("side_30_60", views, 1);
    views.families = {"apriltag_36h11", "aruco_6x6_250"};
    add("mixed_families", views, 1);
    add("empty", views, 1, true);
  } else {
    // Marker size: several small markers per frame (more samples per render), one large one.
    const struct {
      double lo, hi;
      int count;
    } sizes[] = {{10, 14, 8}, {14, 20, 8}, {20, 30, 6}, {30, 60, 4}, {60, 150, 2}, {150, 300, 1}};
    for (const Resolution& r : size_resolutions) {
      for (const auto& size : sizes) {
        MarkerViewSpec views = base_views(r);
        views.min_side_px = size.lo;
        views.max_side_px = size.hi;
        views.markers_per_image = size.count;
        add("side_" + std::to_string(static_cast<int>(size.lo)) + "_" +
                std::to_string(static_cast<int>(size.hi)),
            views, frames);
      }
    }
    for (const auto& [lo, hi] : {std::pair{0.0, 30.0}, {30.0, 60.0}, {60.0, 75.0}}) {
      MarkerViewSpec views = base_views(other);
      views.min_tilt_deg = lo;
      views.max_tilt_deg = hi;
      add("tilt_" + std::to_string(static_cast<int>(lo)) + "_" +
              std::to_string(static_cast<int>(hi)),
          views, frames);
    }
    MarkerViewSpec views = base_views(other);
    views.stressors.uneven_light = true;
    add("lighting", views, frames);
    views = base_views(other);
    views.stressors.shadow_edge = true;
    add("shadow_edge", views, frames);
    views = base_views(other);
    views.stressors.gaussian_blur_sigma_px = 1.5;
    add("blur_gaussian_1.5", views, frames);
    views = base_views(other);
    views.stressors.motion_blur_px = 5;
    add("blur_motion_5", views, frames);
    views = base_views(other);
    views.stressors.noise_sigma_grey = 10;
    add("noise_10", views, frames);
    for (const double fraction : {0.05, 0.10}) {
      views = base_views(other);
      views.stressors.occluded_border_fraction = fraction;
      add("occlusion_" + std::to_string(static_cast<int>(fraction * 100 + 0.5)), views, frames);
    }
    views = base_views(other);
    views.markers_per_image = 24;
    views.min_side_px = 20;
    views.max_side_px = 50;
    views.max_tilt_deg = 45;
    add("many_24", views, frames);
    views = base_views(other);
    views.conditions = MarkerViewSpec::Conditions::kVaried;
    views.stressors.noise_sigma_grey = 0;  // keep the noise kVaried draws
    views.min_side_px = 20;
    views.max_side_px = 120;
    views.max_tilt_deg = 60;
    add("varied", views, frames);
    views = base_views(other);
    views.families = {"apriltag_36h11", "aruco_6x6_250"};
    views.markers_per_image = 6;
    add("mixed_families", views, frames);
    views = base_views(other);
    views.families = {"apriltag_41h12"};
    add("apriltag_41h12", views, frames);
    // Frames without markers: rendered clutter under varied conditions, then the photos.
    for (const Resolution& r : size_resolutions) {
      views = base_views(r);
      views.conditions = MarkerViewSpec::Conditions::kVaried;
      views.stressors.noise_sigma_grey = 0;
      views.background = MarkerViewSpec::BackgroundKind::kTexture;
      views.families = {"apriltag_36h11", "aruco_6x6_250"};
      add("empty", views, full ? 6 : 3, true, 16);
    }
    // What phone photos of real targets show (issue 12): tags on boxes and cubes, small
    // ChArUco markers, and OpenCV's own ChArUco photos. Last, so the buckets above keep their
    // seeds.
    const std::vector<Resolution> photo_resolutions =
        full ? std::vector<Resolution>{kVga, kHd} : std::vector<Resolution>{kVga};
    for (const Resolution& r : photo_resolutions) {
      BucketSpec spec;
      spec.name = "cubes";
      spec.kind = BucketSpec::Kind::kObjects;
      spec.objects.width_px = r.width_px;
      spec.objects.height_px = r.height_px;
      spec.objects.boxes_per_image = r.width_px > kVga.width_px ? 3 : 2;
      spec.frames = frames;
      specs.push_back(std::move(spec));
    }
    for (const Resolution& r : photo_resolutions) {
      BucketSpec spec;
      spec.name = "charuco";
      spec.kind = BucketSpec::Kind::kCharuco;
      spec.charuco.width_px = r.width_px;
      spec.charuco.height_px = r.height_px;
      // From the tutorial board's half-square markers to dense boards' narrow gaps.
      spec.charuco.min_marker_fraction = 0.5;
      spec.frames = frames;
      specs.push_back(std::move(spec));
    }
    BucketSpec photos;
    photos.name = "charuco_photos";
    photos.kind = BucketSpec::Kind::kCharucoPhotos;
    specs.push_back(std::move(photos));
  }
  for (std::size_t i = 0; i < specs.size(); ++i) {
    specs[i].seed = seed + 1000003ULL * (i + 1);
  }
  return specs;
}

}  // namespace waymark::bench
