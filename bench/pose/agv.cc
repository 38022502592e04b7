// Section 2: the AGV set-up of a published study: an A4 sheet with six 50 mm markers (2 rows x 3
// columns, centres 117.5 mm apart along the long side and 150 mm along the short side) about
// 0.42 m from the camera, frontal and tilted; the 15 inter-marker distances from single-marker
// poses and from the joint pose (sheet_pose.h) against the layout's, and each marker's position
// against the truth.

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <waymark/core/camera.h>
#include <waymark/markers/family.h>
#include <waymark/markers/marker_print.h>
#include <waymark/sim/renderer.h>
#include <waymark/sim/scene.h>

#include "pose_method.h"
#include "sections.h"
#include "sheet_pose.h"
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
struct AgvView {
  Scene scene;
  Rigid3 camera_from_sheet;
};

AgvView agv_scene(const Camera& camera, double tilt_deg, std::uint64_t seed) {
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
  AgvView view;
  view.camera_from_sheet =
      Rigid3(camera_from_sheet_rotation, {0.010 * unit(rng), 0.010 * unit(rng), kDistanceM});
  view.scene.camera = camera;
  const MarkerFamily& family = marker_family(kFamily);
  for (int i = 0; i < 6; ++i) {
    const Rigid3 sheet_from_marker(Eigen::Quaterniond::Identity(), marker_on_sheet(i));
    view.scene.targets.push_back({"marker_" + std::to_string(i), print_marker(family, i, kSideM, 1),
                                  view.camera_from_sheet * sheet_from_marker});
  }
  view.scene.background.kind = Background::Kind::kUniform;
  view.scene.background.grey = 235;
  view.scene.noise_sigma_grey = 2;
  return view;
}

struct Tally {
  std::vector<double> errors_mm;           // |d_estimated - d_layout| per pair of markers
  std::vector<double> position_errors_mm;  // per marker: its centre in the camera frame vs truth
  int frames_all_found = 0;
};

// Adds |d_estimated - d_layout| for every pair of markers both measured in the frame (centres in
// any one frame: the camera's or the sheet's).
void score_distances(const std::vector<std::optional<Eigen::Vector3d>>& centres, Tally& tally) {
  for (int i = 0; i < 6; ++i) {
    for (int j = i + 1; j < 6; ++j) {
      if (!centres[i] || !centres[j]) continue;
      const double estimated = (*centres[i] - *centres[j]).norm();
      const double layout = (marker_on_sheet(i) - marker_on_sheet(j)).norm();
      tally.errors_mm.push_back(1000 * std::abs(estimated - layout));
    }
  }
}

// Single-marker poses: each marker's own origin.
void score(const std::vector<MarkerPoseEstimate>& estimates, const Rigid3& camera_from_sheet,
           Tally& tally) {
  std::vector<std::optional<Eigen::Vector3d>> centres(6);
  for (const MarkerPoseEstimate& e : estimates) {
    if (e.id < 0 || e.id >= 6 || centres[e.id]) continue;
    centres[e.id] = e.camera_from_marker.translation_m();
    tally.position_errors_mm.push_back(
        1000 * (*centres[e.id] - camera_from_sheet * marker_on_sheet(e.id)).norm());
  }
  score_distances(centres, tally);
  tally.frames_all_found += std::count_if(centres.begin(), centres.end(),
                                          [](const auto& c) { return c.has_value(); }) == 6;
}

// The joint pose: each marker's centre measured from its own corners with the joint pose held
// (marker_centre_on_sheet) for the distances; where the joint pose puts each marker for the
// positions (a pose fitted to all markers knows where every one of them is).
void score_joint(const std::optional<SheetPoseEstimate>& estimate, const Camera& camera,
                 const Rigid3& camera_from_sheet, Tally& tally) {
  if (!estimate) return;
  std::vector<std::optional<Eigen::Vector3d>> centres(6);
  for (const Detection& d : estimate->markers) {
    if (d.id < 0 || d.id >= 6) continue;
    centres[d.id] = marker_centre_on_sheet(camera, estimate->camera_from_sheet, d.corners_px);
  }
  score_distances(centres, tally);
  for (int i = 0; i < 6; ++i) {
    tally.position_errors_mm.push_back(1000 * (estimate->camera_from_sheet * marker_on_sheet(i) -
                                               camera_from_sheet * marker_on_sheet(i))
                                                  .norm());
  }
  tally.frames_all_found += estimate->markers.size() == 6;
}

// One table row per method: mean of `errors` (a Tally member) per tilt and over all; the same
// into `cells` under `key`.
using TallyErrors = std::vector<double> Tally::*;
void print_rows(std::ostream& out, const std::string& resolution,
                const std::vector<std::string>& names,
                const std::vector<std::vector<Tally>>& tallies, const std::vector<double>& tilts,
                int frames, TallyErrors errors, const std::string& key, nlohmann::json& cells) {
  for (std::size_t m = 0; m < names.size(); ++m) {
    out << "| " << resolution << " | " << names[m] << " | ";
    std::vector<double> all;
    int all_found = 0;
    for (const Tally& tally : tallies[m]) {
      all.insert(all.end(), (tally.*errors).begin(), (tally.*errors).end());
      all_found += tally.frames_all_found;
    }
    out << all_found << "/" << frames * static_cast<int>(tilts.size()) << " |";
    nlohmann::json cell = {{"resolution", resolution},
                           {"method", names[m]},
                           {"measure", key},
                           {"frames_all_found", all_found},
                           {"frames", frames * static_cast<int>(tilts.size())}};
    for (std::size_t t = 0; t < 4; ++t) {
      if (t < tilts.size()) {
        const double mae = mean(tallies[m][t].*errors);
        out << " " << fixed(mae, 4) << " |";
        cell["mean_abs_error_mm_by_tilt"][fixed(tilts[t], 0)] = mae;
        cell["count_by_tilt"][fixed(tilts[t], 0)] = (tallies[m][t].*errors).size();
      } else {
        out << " - |";
      }
    }
    out << " " << fixed(mean(all), 4) << " |\n";
    cell["mean_abs_error_mm"] = mean(all);
    cell["count"] = all.size();
    cells.push_back(cell);
  }
}

constexpr const char* kTableHead =
    "| resolution | method | found all 6 | 0 deg | 17 deg | 20 deg | 30 deg | all |\n"
    "| --- | --- | --- | --- | --- | --- | --- | --- |\n";

}  // namespace

nlohmann::json run_agv(Mode mode, std::uint64_t seed, std::ostream& out) {
  const std::vector<PoseMethod> methods = {waymark_pose_method(), apriltag_ippe_method(),
                                           apriltag_pose_method(), opencv_ippe_method(false),
                                           opencv_ippe_method(true)};
  SheetLayout layout{kFamily, kSideM, {}};
  for (int i = 0; i < 6; ++i) layout.centres_on_sheet.push_back(marker_on_sheet(i));
  const std::vector<SheetPoseMethod> joint_methods = {
      waymark_sheet_pose_method(layout),
      pnp_sheet_pose_method(apriltag_method(2), "apriltag_pnp",
                            "libapriltag 3.3 at its defaults, its corners (converted, "
                            "marker_method.h) + cv::solvePnP SOLVEPNP_ITERATIVE on all of them",
                            layout)};
  std::vector<std::string> names;
  for (const PoseMethod& m : methods) names.push_back(m.name);
  for (const SheetPoseMethod& m : joint_methods) names.push_back(m.name + " (joint)");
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
      << " frames per cell. Single-marker rows: each marker's pose is solved alone, and the "
         "distance between two markers' origins is compared with the layout's. Joint rows: the "
         "sheet's pose is solved from every marker's corners at once (waymark's map pose; "
         "AprilTag 3's corners through cv::solvePnP, as OpenCV's board pose does). A joint pose "
         "assumes the layout, so distances between the markers it places would be the layout's "
         "by construction; instead each marker's centre is measured from its own four corners "
         "with the joint pose held (each corner's ray meets the sheet's plane), which is what the "
         "joint pose lets a robot measure of a marker, and those centres' distances are compared "
         "with the layout's. First table: the 15 pairs of every frame (pairs of markers both "
         "found), mean absolute error in mm. For scale, the study's AprilTag 3 corners + "
         "IPPE_SQUARE: 0.222 mm at 640x480 and 0.030 mm at 3264x1840 (measured earlier).\n\n"
      << kTableHead;
  nlohmann::json cells = nlohmann::json::array();
  std::ostringstream positions;
  for (const auto& [width, height] : resolutions) {
    const Camera camera = Camera::from_horizontal_fov_deg(kHorizontalFovDeg, width, height);
    const std::string resolution = std::to_string(width) + "x" + std::to_string(height);
    std::vector<PoseFn> estimators;
    for (const PoseMethod& m : methods) estimators.push_back(m.make(kFamily, camera, kSideM));
    std::vector<SheetPoseFn> joint_estimators;
    for (const SheetPoseMethod& m : joint_methods) joint_estimators.push_back(m.make(camera));
    // tallies[method][tilt], the single-marker methods first, then the joint ones
    std::vector<std::vector<Tally>> tallies(names.size(), std::vector<Tally>(tilts.size()));
    for (std::size_t t = 0; t < tilts.size(); ++t) {
      std::cerr << "agv: " << resolution << " tilt " << tilts[t] << "\n";
      for (int f = 0; f < frames; ++f) {
        const std::uint64_t s = frame_seed(seed, 2, static_cast<int>(t) + 10 * width, f);
        const AgvView view = agv_scene(camera, tilts[t], s);
        const RenderedImage image = render(view.scene, s);
        for (std::size_t m = 0; m < methods.size(); ++m) {
          score(estimators[m](image.gray), view.camera_from_sheet, tallies[m][t]);
        }
        for (std::size_t m = 0; m < joint_methods.size(); ++m) {
          score_joint(joint_estimators[m](image.gray), camera, view.camera_from_sheet,
                      tallies[methods.size() + m][t]);
        }
      }
    }
    print_rows(out, resolution, names, tallies, tilts, frames, &Tally::errors_mm,
               "inter_marker_distance", cells);
    print_rows(positions, resolution, names, tallies, tilts, frames, &Tally::position_errors_mm,
               "marker_position", cells);
  }
  out << "\nSecond table: each marker's centre in the camera frame against the truth, mean error "
         "in mm (single-marker rows: each marker found, from its own pose; joint rows: all six, "
         "where the joint pose puts them). This is the figure an AGV steers by, and what the "
         "joint pose improves; the distances above hide an error the markers share.\n\n"
      << kTableHead << positions.str() << "\n"
      << std::flush;
  return cells;
}

}  // namespace waymark::bench
