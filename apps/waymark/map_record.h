#pragma once
// The per-frame record of `waymark pose --target MAP.yaml`, in the field names the README
// documents, as JSON (one object per frame):
//   frame, source, time_s, detected (a map pose was found), detect_ms, solve_ms,
//   map: null, or the joint pose camera_from_map (rvec, tvec_m, quaternion_wxyz, distance_m),
//        the camera's place in the map (camera_in_map_m, camera_quaternion_wxyz_in_map: of
//        map_from_camera), reprojection_rms_px, ambiguous, sigma_mm, sigma_along_ray_mm,
//        sigma_deg, corner_sigma_px, and
//        markers_used / markers_rejected: [{family, id, reprojection_rms_px, metadata,
//        corners_px}], a rejected marker's error being what shows it moved,
//        points: [{name, position_px}] the map's points (marker_map_file.h) projected under the
//        joint pose, position_px null for a point behind the camera (outside the image is kept:
//        a robot steers toward a dock it does not see yet),
//   markers_not_in_map: [{family, id, corners_px}] the map's families' markers the map lacks,
//   error: set when the frame could not be read.
// CSV: (the map's points are in the JSON only) one row per map-family marker seen, the frame's
// joint pose repeated on each, then the marker's family, id, status (used, rejected, not_in_map),
// its reprojection_rms_px under the joint pose, its metadata as a JSON object and its corners; a
// frame without markers is one row with those cells empty, so a stream has no gaps.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <waymark/detect/marker_detector.h>
#include <waymark/maps/map_pose.h>

namespace waymark::cli {

struct MapFrameReport {
  int frame = 0;
  std::string source;
  double time_s = 0;
  double detect_ms = 0;
  double solve_ms = 0;
  std::vector<MarkerDetection> markers;  // every detection of the map's families
  std::optional<MapPose> pose;           // its fits index into `markers`
  // With a pose, each of the map's points() projected under it (nullopt behind the camera), in
  // the map's order; empty without a pose.
  std::vector<std::optional<Eigen::Vector2d>> points_px;
  std::string error;  // set when the frame could not be read (Frame::error)
};

nlohmann::json to_json(const MapFrameReport& report, const MarkerMap& map);

std::vector<std::string> map_csv_header();
// The rows of one frame, each in map_csv_header()'s order.
std::vector<std::vector<std::string>> map_csv_rows(const MapFrameReport& report,
                                                   const MarkerMap& map);

}  // namespace waymark::cli
