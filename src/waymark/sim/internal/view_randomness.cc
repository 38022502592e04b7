#include <waymark/sim/internal/view_randomness.h>

#include <cmath>
#include <set>
#include <utility>

namespace waymark::sim_internal {
namespace {

// Decorrelates nearby seeds (seed + i) so every view draws an independent stream.
std::uint64_t mix_seed(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace

Draw::Draw(std::uint64_t seed) : rng_(mix_seed(seed)) {}

double Draw::log_uniform(double lo, double hi) {
  return lo == hi ? lo : std::exp(uniform(std::log(lo), std::log(hi)));
}

void draw_varied_conditions(Draw& draw, int width_px, int height_px, Scene& scene) {
  Lighting& light = scene.lighting;
  light.gain = draw.uniform(0.6, 1.2);
  light.offset_grey = draw.uniform(-20, 30);
  light.gradient = Eigen::Vector2d(draw.uniform(-0.5, 0.5), draw.uniform(-0.5, 0.5));
  light.contrast = draw.chance(0.2) ? draw.uniform(0.3, 0.6) : draw.uniform(0.8, 1.0);
  if (draw.chance(0.2)) {
    light.specular_centre_px =
        Eigen::Vector2d(draw.uniform(0, width_px - 1), draw.uniform(0, height_px - 1));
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

void draw_phone_processing(Draw& draw, const PhoneProcessing& processing, Scene& scene) {
  if (draw.chance(processing.shrunk_chance)) {
    scene.downscale_factor = 5;
    scene.blur.gaussian_sigma_px = draw.uniform(0, 0.2);
    scene.blur.motion_length_px = 0;
  }
  if (draw.chance(processing.sharpen_chance)) {
    scene.sharpening.amount = draw.uniform(processing.min_amount, processing.max_amount);
    scene.sharpening.radius_px = draw.uniform(0.8, 1.6);
  }
  scene.jpeg_quality =
      static_cast<int>(std::lround(draw.uniform(processing.min_quality, processing.max_quality)));
}

std::vector<int> draw_distinct_ids(Draw& draw, const std::vector<int>& allowed, int code_count,
                                   int count) {
  std::vector<int> pool = allowed;
  if (pool.empty()) {
    std::set<int> chosen;
    std::vector<int> ids;
    while (static_cast<int>(ids.size()) < count) {
      const int id = draw.below(code_count);
      if (chosen.insert(id).second) ids.push_back(id);
    }
    return ids;
  }
  for (int i = 0; i < count; ++i) {
    std::swap(pool[i], pool[i + draw.below(static_cast<int>(pool.size()) - i)]);
  }
  pool.resize(static_cast<std::size_t>(count));
  return pool;
}

BackgroundChoice draw_background_choice(Draw& draw, bool have_photos) {
  const double pick = draw.uniform(0, 1);
  if (pick < 0.3 && have_photos) return BackgroundChoice::kPhoto;
  return pick < 0.8 ? BackgroundChoice::kTexture : BackgroundChoice::kUniform;
}

void draw_background(Draw& draw, BackgroundChoice choice, const std::vector<cv::Mat>& photos,
                     Background& background) {
  switch (choice) {
    case BackgroundChoice::kPhoto:
      background.kind = Background::Kind::kImage;
      background.image = photos[draw.bits() % photos.size()];
      return;
    case BackgroundChoice::kTexture:
      background.kind = Background::Kind::kTexture;
      background.texture_seed = draw.bits();
      background.grey = draw.uniform(80, 180);
      return;
    case BackgroundChoice::kUniform:
      background.kind = Background::Kind::kUniform;
      background.grey = draw.uniform(60, 200);
      return;
  }
}

void draw_view_background(Draw& draw, MarkerViewSpec::BackgroundKind kind,
                          const std::vector<cv::Mat>& photos, Background& background) {
  using Kind = MarkerViewSpec::BackgroundKind;
  BackgroundChoice choice = BackgroundChoice::kTexture;
  switch (kind) {
    case Kind::kMixed:
      choice = draw_background_choice(draw, !photos.empty());
      break;
    case Kind::kPhoto:
      choice = BackgroundChoice::kPhoto;  // the specs' validate() demands photos
      break;
    case Kind::kUniform:
      choice = BackgroundChoice::kUniform;
      break;
    case Kind::kTexture:
      break;
  }
  draw_background(draw, choice, photos, background);
}

}  // namespace waymark::sim_internal
