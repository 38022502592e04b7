#pragma once
// What the seeded view generators (checkerboard_views, marker_views, charuco_views,
// marker_object_views) draw alike: the random stream of a view, the "varied" conditions cameras
// meet, a phone's processing, the background and marker ids, so every synthetic set in tests
// and benchmarks varies in the same way.

#include <cstdint>
#include <random>
#include <vector>

#include <opencv2/core/mat.hpp>

#include <waymark/sim/marker_views.h>
#include <waymark/sim/scene.h>

namespace waymark::sim_internal {

// The random stream of one view. Nearby seeds (seed + i) give independent streams.
class Draw {
 public:
  explicit Draw(std::uint64_t seed);
  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }
  // lo..hi with equal weight per factor of range (near and far alike); lo == hi gives lo.
  double log_uniform(double lo, double hi);
  bool chance(double p) { return uniform(0, 1) < p; }
  std::uint64_t bits() { return rng_(); }
  // 0..n-1, n > 0.
  int below(int n) { return static_cast<int>(bits() % static_cast<std::uint64_t>(n)); }

 private:
  std::mt19937_64 rng_;
};

// What cameras meet, drawn for a width_px x height_px image: random gain, offset, gradient,
// sometimes low contrast (0.3-0.6) or a specular hot spot (40-160 grey levels), Gaussian or
// motion blur, noise up to 6 grey levels, JPEG.
void draw_varied_conditions(Draw& draw, int width_px, int height_px, Scene& scene);

// What a phone's image pipeline (and the one who shares the photo) adds: on `shrunk_chance` of
// the views a resize by nearest neighbour from 5 times the size (Scene::downscale_factor 5;
// the optics then blur 0..0.2 px and no motion, replacing what the scene had: a shrunk photo
// is sharp), unsharp-mask sharpening (amount min_amount..max_amount, radius 0.8..1.6 px) on
// `sharpen_chance` of the views, and JPEG at a quality in min_quality..max_quality (1..100).
struct PhoneProcessing {
  double shrunk_chance = 0.0;
  double sharpen_chance = 1.0;
  double min_amount = 0.3;
  double max_amount = 1.2;
  int min_quality = 70;
  int max_quality = 95;
};
void draw_phone_processing(Draw& draw, const PhoneProcessing& processing, Scene& scene);

// `count` distinct ids of a family with `code_count` codes: from `allowed` when it is not
// empty (it must hold at least `count` ids; marker_views passes the family's pool,
// MarkerViewSpec::family_ids or else ids), else from all of them.
std::vector<int> draw_distinct_ids(Draw& draw, const std::vector<int>& allowed, int code_count,
                                   int count);

enum class BackgroundChoice { kPhoto, kTexture, kUniform };
// A photo (30 %, when there are photos), procedural clutter (50 %) or uniform grey (20 %).
BackgroundChoice draw_background_choice(Draw& draw, bool have_photos);
// The background of that kind: one of `photos` (non-empty for kPhoto), clutter of a random seed
// and mean grey 80-180, or a uniform grey of 60-200.
void draw_background(Draw& draw, BackgroundChoice choice, const std::vector<cv::Mat>& photos,
                     Background& background);

// The background a marker-view spec asks for (MarkerViewSpec::BackgroundKind; kMixed draws
// the kind with draw_background_choice, kPhoto needs photos).
void draw_view_background(Draw& draw, MarkerViewSpec::BackgroundKind kind,
                          const std::vector<cv::Mat>& photos, Background& background);

}  // namespace waymark::sim_internal
