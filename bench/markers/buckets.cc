#include "buckets.h"

#include <string>
#include <utility>

#include <waymark/markers/family.h>

#include "nearest_foreign_codes.h"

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

// Marker sizes of the photo buckets: the baseline's, and a spread down to small markers.
struct SideRange {
  const char* suffix;
  double lo, hi;
  int count;
};
constexpr SideRange kPhotoSides[] = {{"", 40, 80, 4}, {"_14_60", 14, 60, 8}};

// Markers of these families are drawn beside apriltag_36h11 in foreign_families, and no method
// is asked for them.
const std::vector<std::string> kForeignFamilies = {"aruco_6x6_250", "aruco_6x6_1000",
                                                   "aruco_mip_36h12", "apriltag_36h10", "artag"};
// Each foreign family's markers are its codes nearest to a turned apriltag_36h11 code: the ones a
// 36h11 decoder correcting a few bits could take for its own (4-6 bits away; the median code of
// these families lies 8 bits from the nearest turned 36h11 code).
constexpr int kForeignCodesPerFamily = 8;

// "aruco_6x6_250 ids 28, 46, 157, 232 (5 bits), 8, 12, 23, 38 (6 bits)".
std::string describe(const std::string& family, const std::vector<NearestForeignCode>& codes) {
  std::string out = family + " ids ";
  for (std::size_t i = 0; i < codes.size(); ++i) {
    out += (i > 0 ? ", " : "") + std::to_string(codes[i].id);
    if (i + 1 == codes.size() || codes[i + 1].bits != codes[i].bits) {
      out += " (" + std::to_string(codes[i].bits) + " bits)";
    }
  }
  return out;
}

// apriltag_36h11 markers, searched, among markers of kForeignFamilies (`markers_per_family` of
// each family per frame), which every method must leave alone. Their ids are computed here with
// nearest_foreign_codes (MarkerFamily's cells and turns), not copied from anywhere.
BucketSpec foreign_families_bucket(Resolution resolution, int markers_per_family, int frames) {
  BucketSpec spec;
  spec.name = "foreign_families";
  spec.frames = frames;
  spec.views = base_views(resolution);
  const MarkerFamily& searched = marker_family("apriltag_36h11");
  spec.searched_families = {std::string(searched.name())};
  spec.views.families = spec.searched_families;
  spec.note = "Searched: apriltag_36h11. Also in view and searched by no method, each family's " +
              std::to_string(kForeignCodesPerFamily) +
              " codes nearest to a turned apriltag_36h11 code (bits apart): ";
  for (const std::string& family : kForeignFamilies) {
    const std::vector<NearestForeignCode> codes =
        nearest_foreign_codes(marker_family(family), searched, kForeignCodesPerFamily);
    spec.views.families.push_back(family);
    for (const NearestForeignCode& c : codes) spec.views.family_ids[family].push_back(c.id);
    spec.note += describe(family, codes) + (family == kForeignFamilies.back() ? "." : "; ");
  }
  spec.views.markers_per_image = markers_per_family * static_cast<int>(spec.views.families.size());
  return spec;
}

}  // namespace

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
  // ViSP's images; `views` gives only their resolution.
  const auto add_visp = [&](std::string name, BucketSpec::Kind kind, Resolution r,
                            std::string note) {
    BucketSpec spec;
    spec.name = std::move(name);
    spec.kind = kind;
    spec.views = base_views(r);
    spec.note = std::move(note);
    specs.push_back(std::move(spec));
  };
  const std::string visp_note =
      "ViSP's renders (visp-images-data), one AprilTag family per frame, each searched for its "
      "own family only; ";
  // ViSP's corner files are its detector's output, libapriltag's corners at quad_decimate 1.
  const std::string apriltag_truth =
      " (libapriltag's own corners at quad_decimate 1, as apriltag_d1's corner error shows), so "
      "the corner columns measure agreement with AprilTag, not accuracy.";
  const auto add_visp_photo = [&]() {
    add_visp("visp_photo", BucketSpec::Kind::kVispPhoto, kVga,
             "ViSP's photo AprilTag.pgm (visp-images-data) of twelve apriltag_36h11; truth: "
             "ViSP's ground_truth_detection.txt" +
                 apriltag_truth);
  };

  if (mode == Mode::kSmoke) {
    MarkerViewSpec views = base_views({320, 240});
    views.markers_per_image = 2;
    add("side_30_60", views, 1);
    views.families = {"apriltag_36h11", "aruco_6x6_250"};
    add("mixed_families", views, 1);
    add("empty", views, 1, true);
    // The one bucket of outside data: smoke_test.cmake checks AprilTag on it, which catches a
    // wrong truth convention.
    add_visp_photo();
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
    // Outside data and real-photo backgrounds, after every other bucket so that their seeds
    // (bucket index) stay as they were.
    add_visp("visp_render", BucketSpec::Kind::kVispRenders, kVga,
             visp_note + "truth: ViSP's corner files corners_*.txt" + apriltag_truth);
    if (full) {
      add_visp("visp_render", BucketSpec::Kind::kVispRenders, kFullHd,
               visp_note +
                   "truth: ViSP's poses cMo_*.txt projected with the intrinsics of ViSP's "
                   "perfApriltagDetection (fx = fy = 2100 px, principal point 960, 540 from the "
                   "image's corner); they fit the renders only to a few tenths of a pixel "
                   "(bench/README.md), which bounds the corner columns.");
    }
    add_visp_photo();
    for (const Resolution& r : size_resolutions) {
      for (const PhotoBackground background :
           {PhotoBackground::kScaled, PhotoBackground::kNative}) {
        for (const SideRange& sides : kPhotoSides) {
          views = base_views(r);
          views.min_side_px = sides.lo;
          views.max_side_px = sides.hi;
          views.markers_per_image = sides.count;
          const bool scaled = background == PhotoBackground::kScaled;
          add(std::string(scaled ? "photo_scaled" : "photo_native") + sides.suffix, views, frames);
          specs.back().photo_background = background;
          specs.back().note =
              scaled ? "Every frame on a natural photo scaled to cover it (soft, large structures)."
                     : "Every frame on a natural photo at its own pixel scale (cropped, or "
                       "mirror-tiled where smaller than the frame).";
        }
      }
    }
    specs.push_back(foreign_families_bucket(other, full ? 2 : 1, frames));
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
    photos.note =
        "OpenCV's ChArUco and marker tutorial photos (opencv-doc), as shipped; no corner truth, so "
        "scored by the ids printed there, and corners compared with opencv's.";
    specs.push_back(std::move(photos));
  }
  for (std::size_t i = 0; i < specs.size(); ++i) {
    specs[i].seed = seed + 1000003ULL * (i + 1);
  }
  return specs;
}

}  // namespace waymark::bench
