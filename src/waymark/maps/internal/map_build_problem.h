#pragma once
// The state that map building's stages share (maps/map_builder.h): the markers seen, every
// observation of one, the views, and which of them are placed so far.

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include <waymark/core/camera.h>
#include <waymark/core/rigid3.h>
#include <waymark/markers/family.h>
#include <waymark/pose/marker_pose.h>

namespace waymark::internal {

struct BuildMarker {
  const MarkerFamily* family = nullptr;
  int id = 0;
  double side_m = 0;
  std::array<Eigen::Vector3d, 4> corners_in_marker;  // marker_geometry.h's, at side_m
  bool left_out = false;  // moved or printed twice (map_builder.h): no longer placed or used
  // The views that show its id at two places or more (map_builder.h, step 1): printed twice.
  std::vector<std::size_t> views_seen_twice;
  bool placed = false;
  Rigid3 map_from_marker;
};

struct BuildObservation {
  std::size_t view = 0;
  std::size_t marker = 0;  // index into BuildProblem::markers
  std::array<Eigen::Vector2d, 4> corners_px;
  std::optional<MarkerPose> own_pose;  // nullopt when its corners give no pose (degenerate)
};

struct BuildView {
  bool posed = false;
  Rigid3 camera_from_map;
};

struct BuildProblem {
  Camera camera;
  std::vector<BuildMarker> markers;
  std::vector<BuildObservation> observations;
  std::vector<BuildView> views;
  std::size_t anchor = 0;  // index into markers

  // Whether the observation takes part: its marker placed and not left out, its view posed.
  bool in_use(const BuildObservation& o) const {
    const BuildMarker& m = markers[o.marker];
    return m.placed && !m.left_out && views[o.view].posed;
  }
  // RMS distance of the observation's corners from their projections under the current poses,
  // pixels; infinity when a corner falls behind the camera.
  double observation_rms_px(const BuildObservation& o) const;
};

}  // namespace waymark::internal
