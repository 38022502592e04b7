// Section 2: the AGV set-up of a published study: an A4 sheet with six 50 mm markers (2 rows x 3
// columns, centres 117.5 mm apart along the long side and 150 mm along the short side) about
// 0.42 m from the camera, frontal and tilted; the 15 inter-marker distances from single-marker
// poses against the layout's.

#include <cmath>
#include <iostream>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <waymark/core/camera.h>
#include <waymark/markers/family.h>
#include <waymark/markers/marker_print.h>
#include <waymark/sim/renderer.h>
#include <waymark/sim/scene.h>

#include "pose_method.h"
#include "sections.h"
#include "statistics.h"

namespace waymark::bench {
namespace {

constexpr double kSideM = 0.05;
constexpr double kDistanceM = 0.42;
// Wide enough that every marker's quiet zone stays in view at 16:9 (3264x1840) with the shifts
// and turns below: with 62 degrees and turns up to 10 degrees a first run cut a bottom marker's
// quiet zone at the image edge.
constexpr double kHorizontalFovDeg = 66;
const char* const kFamily = "apriltag_36h11";

// Marker i's centre on the sheet (sheet frame: x along the long side, y up, z out of the face).
Eigen::Vector3d marker_on_sheet(int i) { return {0.1175 * (i % 3 - 1), i < 3 ? 0.075 : -0.075, 0}; }

// The sheet 0.42 m away on the optical axis, shifted up to 10 mm across it, turned up to 5
// degrees in its plane and tilted about its long axis (or, on a third of the frames, its short
// axis) by `tilt_deg` either way; the sheet's paper as a light uniform background around the
// markers' white quiet zones, sensor noise 2 grey levels.
Scene agv_scene(const Camera& camera, double tilt_deg, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1, 1);
  const double deg = std::numbers::pi / 180;
  const double sign = unit(rng) < 0 ? -1 : 1;
  const Eigen::Vector3d tilt_axis =
      unit(rng) < -1.0 / 3 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitX();
  const Eigen::Quaterniond camera_from_sheet_rotation =
      Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX())) *
      Eigen::Quaterniond(Eigen::AngleAxisd(sign * tilt_deg * deg, tilt_axis)) *
      Eigen::Quaterniond(Eigen::AngleAxisd(5 * deg * unit(rng), Eigen::Vector3d::UnitZ()));
  const Rigid3 camera_from_sheet(camera_from_sheet_rotation,
                                 {0.010 * unit(rng), 0.010 * unit(rng), kDistanceM});
  Scene scene;
  scene.camera = camera;
  const MarkerFamily& family = marker_family(kFamily);
  for (int i = 0; i < 6; ++i) {
    const Rigid3 sheet_from_marker(Eigen::Quaterniond::Identity(), marker_on_sheet(i));
    scene.targets.push_back({"marker_" + std::to_string(i), print_marker(family, i, kSideM, 1),
                             camera_from_sheet * sheet_from_marker});
  }
  scene.background.kind = Background::Kind::kUniform;
  scene.background.grey = 235;
  scene.noise_sigma_grey = 2;
  return scene;
}

struct Tally {
  std::vector<double> errors_mm;
  int frames_all_found = 0;
};

// Adds |d_estimated - d_layout| for every pair of markers both found in the frame.
void score(const std::vector<MarkerPoseEstimate>& estimates, Tally& tally) {
  std::vector<const MarkerPoseEstimate*> by_id(6, nullptr);
  for (const MarkerPoseEstimate& e : estimates) {
    if (e.id >= 0 && e.id < 6 && !by_id[e.id]) by_id[e.id] = &e;
  }
  int found = 0;
  for (int i = 0; i < 6; ++i) {
    if (!by_id[i]) continue;
    ++found;
    for (int j = i + 1; j < 6; ++j) {
      if (!by_id[j]) continue;
      const double estimated = (by_id[i]->camera_from_marker.translation_m() -
                                by_id[j]->camera_from_marker.translation_m())
                                   .norm();
      const double layout = (marker_on_sheet(i) - marker_on_sheet(j)).norm();
      tally.errors_mm.push_back(1000 * std::abs(estimated - layout));
    }
  }
  tally.frames_all_found += found == 6;
}

double mean(const std::vector<double>& v) {
  if (v.empty()) return std::nan("");
  double sum = 0;
  for (double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

}  // namespace

nlohmann::json run_agv(Mode mode, std::uint64_t seed, std::ostream& out) {
  const std::vector<PoseMethod> methods = {waymark_pose_method(), apriltag_ippe_method(),
                                           apriltag_pose_method(), opencv_ippe_method(false),
                                           opencv_ippe_method(true)};
  std::vector<std::pair<int, int>> resolutions = {{640, 480}};
  if (mode != Mode::kSmoke) resolutions.push_back({3264, 1840});
  std::vector<double> tilts = {0, 17, 20, 30};
  if (mode == Mode::kSmoke) tilts = {0};
  const int frames = mode == Mode::kFull ? 8 : mode == Mode::kQuick ? 2 : 1;

  out << "## 2. AGV set-up: 15 inter-marker distances on an A4 sheet\n\n"
      << "Six " << kFamily << " markers of 50 mm (ids 0-5; 2 rows x 3 columns, centres 117.5 mm "
      << "apart along the long side, 150 mm along the short side) on one plane " << kDistanceM
      << " m from the camera (" << kHorizontalFovDeg
      << " degree horizontal field of view, no distortion), shifted up to 10 mm, turned up to 5 "
         "degrees in the plane, tilted by the given angle either way about the sheet's long axis "
         "(a third of the frames: its short axis); paper grey 235 around the quiet zones, noise "
         "2 grey levels; "
      << frames
      << " frames per cell. Each marker's pose is solved alone; the distance between two "
         "markers' origins against the layout's, for the 15 pairs of every frame (pairs of "
         "markers both found): mean absolute error in mm. For scale, the study's AprilTag 3 "
         "corners + IPPE_SQUARE: 0.222 mm at 640x480 and 0.030 mm at 3264x1840 (measured "
         "earlier).\n\n";
  out << "| resolution | method | found all 6 | 0 deg | 17 deg | 20 deg | 30 deg | all |\n"
      << "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  nlohmann::json cells = nlohmann::json::array();
  for (const auto& [width, height] : resolutions) {
    const Camera camera = Camera::from_horizontal_fov_deg(kHorizontalFovDeg, width, height);
    const std::string resolution = std::to_string(width) + "x" + std::to_string(height);
    std::vector<PoseFn> estimators;
    for (const PoseMethod& m : methods) estimators.push_back(m.make(kFamily, camera, kSideM));
    // tallies[method][tilt]
    std::vector<std::vector<Tally>> tallies(methods.size(), std::vector<Tally>(tilts.size()));
    for (std::size_t t = 0; t < tilts.size(); ++t) {
      std::cerr << "agv: " << resolution << " tilt " << tilts[t] << "\n";
      for (int f = 0; f < frames; ++f) {
        const std::uint64_t s = frame_seed(seed, 2, static_cast<int>(t) + 10 * width, f);
        const RenderedImage image = render(agv_scene(camera, tilts[t], s), s);
        for (std::size_t m = 0; m < methods.size(); ++m) {
          score(estimators[m](image.gray), tallies[m][t]);
        }
      }
    }
    for (std::size_t m = 0; m < methods.size(); ++m) {
      out << "| " << resolution << " | " << methods[m].name << " | ";
      std::vector<double> all;
      int all_found = 0;
      for (const Tally& tally : tallies[m]) {
        all.insert(all.end(), tally.errors_mm.begin(), tally.errors_mm.end());
        all_found += tally.frames_all_found;
      }
      out << all_found << "/" << frames * static_cast<int>(tilts.size()) << " |";
      nlohmann::json cell = {{"resolution", resolution},
                             {"method", methods[m].name},
                             {"frames_all_found", all_found},
                             {"frames", frames * static_cast<int>(tilts.size())}};
      for (std::size_t t = 0; t < 4; ++t) {
        if (t < tilts.size()) {
          const double mae = mean(tallies[m][t].errors_mm);
          out << " " << fixed(mae, 3) << " |";
          cell["mean_abs_error_mm_by_tilt"][fixed(tilts[t], 0)] = mae;
          cell["pairs_by_tilt"][fixed(tilts[t], 0)] = tallies[m][t].errors_mm.size();
        } else {
          out << " - |";
        }
      }
      out << " " << fixed(mean(all), 3) << " |\n";
      cell["mean_abs_error_mm"] = mean(all);
      cell["pairs"] = all.size();
      cells.push_back(cell);
    }
  }
  out << "\n" << std::flush;
  return cells;
}

}  // namespace waymark::bench
