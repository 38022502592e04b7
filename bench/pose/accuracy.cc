// Section 1: single markers rendered over distance, tilt, noise and blur buckets; the pose error
// of every method on the markers it found.

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include <waymark/core/camera.h>
#include <waymark/sim/marker_views.h>

#include "pose_error.h"
#include "pose_method.h"
#include "sections.h"
#include "statistics.h"

namespace waymark::bench {
namespace {

constexpr double kMarkerSideM = 0.1;

struct AccuracyBucket {
  std::string name;
  std::string what;
  double min_side_px, max_side_px, min_tilt_deg, max_tilt_deg;
  double noise_grey = 2;
  double blur_sigma_px = 0;
};

// The printed square's side as seen sets the distance (fx * 0.1 m / side); noise 2 grey levels
// (a good sensor) everywhere but on the clean bucket, which checks every method's conventions.
const std::vector<AccuracyBucket>& buckets() {
  static const std::vector<AccuracyBucket> all = {
      {"clean", "60-120 px, tilt 10-40 deg, no noise (conventions check)", 60, 120, 10, 40, 0},
      {"far", "16-30 px, tilt 0-40 deg", 16, 30, 0, 40},
      {"mid", "30-60 px, tilt 0-40 deg", 30, 60, 0, 40},
      {"near", "100-200 px, tilt 0-40 deg", 100, 200, 0, 40},
      {"tilt_60", "40-80 px, tilt 50-65 deg", 40, 80, 50, 65},
      {"noise_8", "40-80 px, tilt 0-40 deg, noise 8 grey", 40, 80, 0, 40, 8},
      {"blur_2", "40-80 px, tilt 0-40 deg, Gaussian blur 2 px", 40, 80, 0, 40, 2, 2},
  };
  return all;
}

struct Resolution {
  int width, height;
  std::string name() const { return std::to_string(width) + "x" + std::to_string(height); }
};

struct Errors {
  int markers = 0;
  std::vector<double> translation_mm, translation_pct, rotation_deg, distance_m;
  Eigen::Vector2d lateral_sum_px = Eigen::Vector2d::Zero();
};

struct Summary {
  double t_median_mm, t_p95_mm, t_median_pct, t_p95_pct, r_median_deg, r_p95_deg;
};
Summary summarise(const Errors& e) {
  return {median(e.translation_mm),  quantile(e.translation_mm, 0.95),
          median(e.translation_pct), quantile(e.translation_pct, 0.95),
          median(e.rotation_deg),    quantile(e.rotation_deg, 0.95)};
}

Errors run_cell(const PoseMethod& method, const std::string& family, const Resolution& resolution,
                const std::vector<MarkerView>& views) {
  const Camera camera = Camera::from_horizontal_fov_deg(70, resolution.width, resolution.height);
  const PoseFn estimate = method.make(family, camera, kMarkerSideM);
  Errors errors;
  for (const MarkerView& view : views) {
    const Rigid3& truth = view.rendered.truth[0].camera_from_target;
    ++errors.markers;
    for (const MarkerPoseEstimate& m : estimate(view.rendered.gray)) {
      if (m.id != view.markers[0].id) continue;
      const PoseError e = pose_error(camera, m.camera_from_marker, truth);
      errors.translation_mm.push_back(e.translation_mm);
      errors.translation_pct.push_back(e.translation_pct);
      errors.rotation_deg.push_back(e.rotation_deg);
      errors.distance_m.push_back(truth.translation_m().norm());
      errors.lateral_sum_px += e.lateral_px;
      break;
    }
  }
  return errors;
}

std::vector<MarkerView> render_views(const std::string& family, const Resolution& resolution,
                                     const AccuracyBucket& bucket, int frames, std::uint64_t seed,
                                     int cell) {
  MarkerViewSpec spec;
  spec.width_px = resolution.width;
  spec.height_px = resolution.height;
  spec.families = {family};
  spec.marker_side_m = kMarkerSideM;
  spec.min_side_px = bucket.min_side_px;
  spec.max_side_px = bucket.max_side_px;
  spec.min_tilt_deg = bucket.min_tilt_deg;
  spec.max_tilt_deg = bucket.max_tilt_deg;
  spec.stressors.noise_sigma_grey = bucket.noise_grey;
  spec.stressors.gaussian_blur_sigma_px = bucket.blur_sigma_px;
  std::vector<MarkerView> views;
  for (int f = 0; f < frames; ++f)
    views.push_back(random_marker_view(spec, frame_seed(seed, 1, cell, f)));
  return views;
}

std::string ratio(double waymark, double best_peer) {
  if (std::isnan(waymark) || std::isnan(best_peer) || best_peer <= 0) return "-";
  return fixed(waymark / best_peer, 2);
}

}  // namespace

nlohmann::json run_accuracy(Mode mode, std::uint64_t seed, std::ostream& out) {
  const std::vector<PoseMethod> methods = single_marker_pose_methods();
  std::vector<Resolution> resolutions = {{640, 480}};
  if (mode == Mode::kFull) resolutions.push_back({1280, 720});
  const int frames = mode == Mode::kFull ? 80 : mode == Mode::kQuick ? 12 : 2;
  std::vector<AccuracyBucket> used = buckets();
  if (mode == Mode::kSmoke) used.resize(2);

  out << "## 1. Pose accuracy, single markers\n\n"
      << "One marker of side " << kMarkerSideM * 1000
      << " mm per frame (sim/marker_views.h: texture background, one cell of quiet zone), a 70 "
         "degree horizontal field of view, no distortion, "
      << frames
      << " frames per bucket. Errors on the markers each method found (right id): translation "
         "|t - t_true| in mm and in % of the distance, rotation angle in degrees; median and 95th "
         "percentile. `ratio` (waymark rows): waymark / the best peer on that statistic (< 1: "
         "waymark better), translation median, p95 / rotation median, p95. `lateral px`: mean "
         "signed error of the centre across the line of sight, px (a half-pixel convention error "
         "shows as 0.5).\n\n";
  for (const PoseMethod& m : methods) out << "- " << m.name << ": " << m.settings << "\n";
  out << "\n";

  nlohmann::json cells = nlohmann::json::array();
  int cell_index = 0;
  for (const Resolution& resolution : resolutions) {
    for (const std::string family : {"apriltag_36h11", "aruco_6x6_250"}) {
      out << "### " << family << " at " << resolution.name() << "\n\n"
          << "| bucket | method | found | distance m | t median mm | t p95 mm | t median % | t p95 "
             "% | rot median deg | rot p95 deg | lateral px | ratio t | ratio rot |\n"
          << "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
      for (const AccuracyBucket& bucket : used) {
        std::cerr << "accuracy: " << family << " " << bucket.name << " at " << resolution.name()
                  << "\n";
        const std::vector<MarkerView> views =
            render_views(family, resolution, bucket, frames, seed, cell_index++);
        std::map<std::string, Errors> errors;
        for (const PoseMethod& m : methods) {
          if (m.reads(family)) errors[m.name] = run_cell(m, family, resolution, views);
        }
        // The best peer per statistic: the lowest among the peers that found a marker.
        Summary best{};
        for (double Summary::*field :
             {&Summary::t_median_mm, &Summary::t_p95_mm, &Summary::t_median_pct,
              &Summary::t_p95_pct, &Summary::r_median_deg, &Summary::r_p95_deg}) {
          best.*field = std::numeric_limits<double>::quiet_NaN();
          for (const auto& [name, e] : errors) {
            if (name == "waymark" || e.translation_mm.empty()) continue;
            const double v = summarise(e).*field;
            if (std::isnan(best.*field) || v < best.*field) best.*field = v;
          }
        }
        for (const PoseMethod& m : methods) {
          if (!errors.count(m.name)) continue;
          const Errors& e = errors[m.name];
          const Summary s = summarise(e);
          const int found = static_cast<int>(e.translation_mm.size());
          const Eigen::Vector2d lateral = e.lateral_sum_px / std::max(found, 1);
          const bool is_waymark = m.name == "waymark";
          out << "| " << bucket.name << " | " << m.name << " | " << found << "/" << e.markers
              << " | " << fixed(median(e.distance_m), 2) << " | " << fixed(s.t_median_mm, 2)
              << " | " << fixed(s.t_p95_mm, 2) << " | " << fixed(s.t_median_pct, 3) << " | "
              << fixed(s.t_p95_pct, 3) << " | " << fixed(s.r_median_deg, 3) << " | "
              << fixed(s.r_p95_deg, 3) << " | " << fixed(lateral.x(), 3) << ", "
              << fixed(lateral.y(), 3) << " | "
              << (is_waymark ? ratio(s.t_median_mm, best.t_median_mm) + ", " +
                                   ratio(s.t_p95_mm, best.t_p95_mm)
                             : "")
              << " | "
              << (is_waymark ? ratio(s.r_median_deg, best.r_median_deg) + ", " +
                                   ratio(s.r_p95_deg, best.r_p95_deg)
                             : "")
              << " |\n";
          nlohmann::json cell = {{"resolution", resolution.name()},
                                 {"family", family},
                                 {"bucket", bucket.name},
                                 {"bucket_spec", bucket.what},
                                 {"method", m.name},
                                 {"markers", e.markers},
                                 {"found", found},
                                 {"distance_median_m", median(e.distance_m)},
                                 {"translation_median_mm", s.t_median_mm},
                                 {"translation_p95_mm", s.t_p95_mm},
                                 {"translation_median_pct", s.t_median_pct},
                                 {"translation_p95_pct", s.t_p95_pct},
                                 {"rotation_median_deg", s.r_median_deg},
                                 {"rotation_p95_deg", s.r_p95_deg},
                                 {"mean_lateral_px", {lateral.x(), lateral.y()}}};
          if (is_waymark) {
            cell["ratio_to_best_peer"] = {{"translation_median", s.t_median_mm / best.t_median_mm},
                                          {"translation_p95", s.t_p95_mm / best.t_p95_mm},
                                          {"rotation_median", s.r_median_deg / best.r_median_deg},
                                          {"rotation_p95", s.r_p95_deg / best.r_p95_deg}};
          }
          cells.push_back(cell);
        }
      }
      out << "\n" << std::flush;
    }
  }
  return cells;
}

}  // namespace waymark::bench
