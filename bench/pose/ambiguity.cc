// Section 3: the planar ambiguity on small, far, nearly frontal markers: how often each method's
// pose is the wrong one of the pair, and whether waymark's `ambiguous` flag says so.

#include <iostream>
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

constexpr double kWrongDeg = 5;

struct Counts {
  int found = 0;
  int wrong = 0;    // rotation error > kWrongDeg
  int flipped = 0;  // of those, with the normal nearer its mirror image: the other solution
  int flagged = 0;  // waymark: `ambiguous`
  int flipped_flagged = 0;
  int wrong_flagged = 0;
  std::vector<double> rotation_deg;
};

double pct(int part, int whole) { return whole > 0 ? 100.0 * part / whole : std::nan(""); }

}  // namespace

nlohmann::json run_ambiguity(Mode mode, std::uint64_t seed, std::ostream& out) {
  const std::vector<PoseMethod> methods = single_marker_pose_methods();
  MarkerViewSpec spec;
  spec.families = {"apriltag_36h11"};
  spec.markers_per_image = 4;
  spec.marker_side_m = 0.05;
  spec.min_side_px = 14;
  spec.max_side_px = 24;
  spec.min_tilt_deg = 0;
  spec.max_tilt_deg = 15;
  spec.stressors.noise_sigma_grey = 2;
  const int frames = mode == Mode::kFull ? 200 : mode == Mode::kQuick ? 40 : 2;
  const Camera camera =
      Camera::from_horizontal_fov_deg(spec.horizontal_fov_deg, spec.width_px, spec.height_px);

  out << "## 3. Ambiguity sweep: small, far, nearly frontal markers\n\n"
      << frames << " frames of 640x480, " << spec.markers_per_image << " apriltag_36h11 markers "
      << "of 50 mm each, " << spec.min_side_px << "-" << spec.max_side_px
      << " px (about 1.0-1.6 m), tilt 0-" << spec.max_tilt_deg
      << " deg, noise 2 grey levels, texture background. `wrong`: rotation error over " << kWrongDeg
      << " deg; `flipped`: wrong with the marker normal nearer the truth's normal mirrored about "
         "the line of sight than the truth's own (the other solution of the pair). For waymark, "
         "`ambiguous`: MarkerPose::ambiguous set (default options), over all its markers, "
         "its wrong ones and its flipped ones.\n\n"
      << "| method | found | wrong | flipped | rot median deg | ambiguous (all) | ambiguous when "
         "wrong | ambiguous when flipped |\n"
      << "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  std::vector<PoseFn> estimators;
  for (const PoseMethod& m : methods) {
    estimators.push_back(m.make(spec.families[0], camera, spec.marker_side_m));
  }
  std::vector<Counts> counts(methods.size());
  int markers = 0;
  std::cerr << "ambiguity: " << frames << " frames\n";
  for (int f = 0; f < frames; ++f) {
    const MarkerView view = random_marker_view(spec, frame_seed(seed, 3, 0, f));
    markers += static_cast<int>(view.markers.size());
    for (std::size_t m = 0; m < methods.size(); ++m) {
      for (const MarkerPoseEstimate& e : estimators[m](view.rendered.gray)) {
        for (std::size_t i = 0; i < view.markers.size(); ++i) {
          if (view.markers[i].id != e.id) continue;
          const Rigid3& truth = view.rendered.truth[i].camera_from_target;
          Counts& c = counts[m];
          const double rotation_deg = pose_error(camera, e.camera_from_marker, truth).rotation_deg;
          const bool wrong = rotation_deg > kWrongDeg;
          const bool flipped = wrong && normal_is_mirrored(e.camera_from_marker, truth);
          ++c.found;
          c.wrong += wrong;
          c.flipped += flipped;
          c.flagged += e.ambiguous;
          c.flipped_flagged += flipped && e.ambiguous;
          c.wrong_flagged += wrong && e.ambiguous;
          c.rotation_deg.push_back(rotation_deg);
          break;
        }
      }
    }
  }
  nlohmann::json cells = nlohmann::json::array();
  for (std::size_t m = 0; m < methods.size(); ++m) {
    const Counts& c = counts[m];
    const bool is_waymark = methods[m].name == "waymark";
    out << "| " << methods[m].name << " | " << c.found << "/" << markers << " | " << c.wrong << " ("
        << fixed(pct(c.wrong, c.found), 1) << " %) | " << c.flipped << " ("
        << fixed(pct(c.flipped, c.found), 1) << " %) | " << fixed(median(c.rotation_deg), 2)
        << " | "
        << (is_waymark
                ? std::to_string(c.flagged) + " (" + fixed(pct(c.flagged, c.found), 1) + " %)"
                : "n/a")
        << " | "
        << (is_waymark ? std::to_string(c.wrong_flagged) + " of " + std::to_string(c.wrong) : "n/a")
        << " | "
        << (is_waymark ? std::to_string(c.flipped_flagged) + " of " + std::to_string(c.flipped)
                       : "n/a")
        << " |\n";
    nlohmann::json cell = {{"method", methods[m].name},
                           {"markers", markers},
                           {"found", c.found},
                           {"wrong", c.wrong},
                           {"flipped", c.flipped},
                           {"rotation_median_deg", median(c.rotation_deg)},
                           {"wrong_threshold_deg", kWrongDeg}};
    if (is_waymark) {
      cell["ambiguous"] = c.flagged;
      cell["flipped_and_ambiguous"] = c.flipped_flagged;
      cell["wrong_and_ambiguous"] = c.wrong_flagged;
    }
    cells.push_back(cell);
  }
  out << "\n" << std::flush;
  return cells;
}

}  // namespace waymark::bench
