#include "map_record.h"

namespace waymark::cli {
namespace {

nlohmann::json to_array(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
nlohmann::json to_array(const Eigen::Vector4d& v) { return {v[0], v[1], v[2], v[3]}; }

nlohmann::json corners_json(const MarkerDetection& m) {
  nlohmann::json corners = nlohmann::json::array();
  for (const Eigen::Vector2d& c : m.corners_px) corners.push_back({c.x(), c.y()});
  return corners;
}

nlohmann::json fits_json(const std::vector<MapMarkerFit>& fits,
                         const std::vector<MarkerDetection>& markers) {
  nlohmann::json out = nlohmann::json::array();
  for (const MapMarkerFit& fit : fits) {
    nlohmann::json metadata = nlohmann::json::object();
    for (const auto& [key, value] : fit.marker->metadata) metadata[key] = value;
    out.push_back({{"family", std::string(fit.marker->family->name())},
                   {"id", fit.marker->id},
                   {"reprojection_rms_px", fit.reprojection_rms_px},
                   {"metadata", std::move(metadata)},
                   {"corners_px", corners_json(markers.at(fit.detection))}});
  }
  return out;
}

nlohmann::json pose_json(const MapPose& pose, const std::vector<MarkerDetection>& markers) {
  const Rigid3& camera_from_map = pose.camera_from_map;
  const Rigid3 map_from_camera = camera_from_map.inverse();
  return {{"rvec", to_array(camera_from_map.rvec())},
          {"tvec_m", to_array(camera_from_map.translation_m())},
          {"quaternion_wxyz", to_array(camera_from_map.quaternion_wxyz())},
          {"distance_m", camera_from_map.translation_m().norm()},
          {"camera_in_map_m", to_array(map_from_camera.translation_m())},
          {"camera_quaternion_wxyz_in_map", to_array(map_from_camera.quaternion_wxyz())},
          {"reprojection_rms_px", pose.reprojection_rms_px},
          {"ambiguous", pose.ambiguous},
          {"sigma_mm", to_array(pose.sigma.translation_mm)},
          {"sigma_along_ray_mm", pose.sigma.along_ray_mm},
          {"sigma_deg", to_array(pose.sigma.rotation_deg)},
          {"corner_sigma_px", pose.corner_sigma_px},
          {"markers_used", fits_json(pose.used, markers)},
          {"markers_rejected", fits_json(pose.rejected, markers)}};
}

}  // namespace

nlohmann::json to_json(const MapFrameReport& report, const MarkerMap& map) {
  nlohmann::json not_in_map = nlohmann::json::array();
  for (const MarkerDetection& m : report.markers) {
    if (map.find(*m.family, m.id) != nullptr) continue;
    not_in_map.push_back(
        {{"family", std::string(m.family->name())}, {"id", m.id}, {"corners_px", corners_json(m)}});
  }
  nlohmann::json record = {
      {"frame", report.frame},
      {"source", report.source},
      {"time_s", report.time_s},
      {"detected", report.pose.has_value()},
      {"detect_ms", report.detect_ms},
      {"solve_ms", report.solve_ms},
      {"map", report.pose ? pose_json(*report.pose, report.markers) : nlohmann::json()},
      {"markers_not_in_map", std::move(not_in_map)}};
  if (!report.error.empty()) record["error"] = report.error;
  return record;
}

}  // namespace waymark::cli
