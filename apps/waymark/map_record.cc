#include "map_record.h"

#include <iterator>

#include <waymark/io/result_writer.h>

#include "json_arrays.h"
#include "pose_fields.h"

namespace waymark::cli {
namespace {

constexpr const char* kFrameColumns[] = {"frame",    "source",    "time_s",
                                         "detected", "detect_ms", "solve_ms"};
// The joint pose's columns, after the frame's.
std::vector<std::string> pose_columns() {
  std::vector<std::string> columns = transform_columns();
  for (const char* name : {"distance_m", "camera_in_map_x_m", "camera_in_map_y_m",
                           "camera_in_map_z_m", "reprojection_rms_px", "ambiguous"}) {
    columns.emplace_back(name);
  }
  append_columns(columns, sigma_columns());
  return columns;
}
constexpr const char* kMarkerColumns[] = {"family",
                                          "id",
                                          "status",
                                          "marker_reprojection_rms_px",
                                          "metadata",
                                          "top_left_x_px",
                                          "top_left_y_px",
                                          "top_right_x_px",
                                          "top_right_y_px",
                                          "bottom_right_x_px",
                                          "bottom_right_y_px",
                                          "bottom_left_x_px",
                                          "bottom_left_y_px",
                                          "error"};

nlohmann::json corners_json(const MarkerDetection& m) {
  nlohmann::json corners = nlohmann::json::array();
  for (const Eigen::Vector2d& c : m.corners_px) corners.push_back({c.x(), c.y()});
  return corners;
}

nlohmann::json metadata_json(const MapMarker& marker) {
  nlohmann::json metadata = nlohmann::json::object();
  for (const auto& [key, value] : marker.metadata) metadata[key] = value;
  return metadata;
}

nlohmann::json fits_json(const std::vector<MapMarkerFit>& fits,
                         const std::vector<MarkerDetection>& markers) {
  nlohmann::json out = nlohmann::json::array();
  for (const MapMarkerFit& fit : fits) {
    out.push_back({{"family", std::string(fit.marker->family->name())},
                   {"id", fit.marker->id},
                   {"reprojection_rms_px", fit.reprojection_rms_px},
                   {"metadata", metadata_json(*fit.marker)},
                   {"corners_px", corners_json(markers.at(fit.detection))}});
  }
  return out;
}

nlohmann::json points_json(const MapFrameReport& report, const MarkerMap& map) {
  nlohmann::json out = nlohmann::json::array();
  for (std::size_t i = 0; i < report.points_px.size(); ++i) {
    const std::optional<Eigen::Vector2d>& px = report.points_px[i];
    out.push_back({{"name", map.points().at(i).name},
                   {"position_px", px ? to_array(*px) : nlohmann::json()}});
  }
  return out;
}

nlohmann::json pose_json(const MapFrameReport& report, const MarkerMap& map) {
  const MapPose& pose = *report.pose;
  const std::vector<MarkerDetection>& markers = report.markers;
  const Rigid3& camera_from_map = pose.camera_from_map;
  const Rigid3 map_from_camera = camera_from_map.inverse();
  nlohmann::json out = {
      {"distance_m", camera_from_map.translation_m().norm()},
      {"camera_in_map_m", to_array(map_from_camera.translation_m())},
      {"camera_quaternion_wxyz_in_map", to_array(map_from_camera.quaternion_wxyz())},
      {"reprojection_rms_px", pose.reprojection_rms_px},
      {"ambiguous", pose.ambiguous},
      {"markers_used", fits_json(pose.used, markers)},
      {"markers_rejected", fits_json(pose.rejected, markers)},
      {"points", points_json(report, map)}};
  add_transform(out, camera_from_map);
  add_sigma(out, pose.sigma, pose.corner_sigma_px);
  return out;
}

std::vector<std::string> pose_cells(const MapPose& pose) {
  std::vector<std::string> cells;
  const Rigid3& camera_from_map = pose.camera_from_map;
  append_transform_cells(cells, camera_from_map);
  cells.push_back(csv_number(camera_from_map.translation_m().norm()));
  append_numbers(cells, camera_from_map.inverse().translation_m());
  cells.push_back(csv_number(pose.reprojection_rms_px));
  cells.push_back(pose.ambiguous ? "true" : "false");
  append_sigma_cells(cells, pose.sigma, pose.corner_sigma_px);
  return cells;
}

// The marker cells of one detection: how the joint pose treated it.
std::vector<std::string> marker_cells(const MapFrameReport& report, std::size_t detection,
                                      const MarkerMap& map) {
  const MarkerDetection& m = report.markers[detection];
  std::string status = "not_in_map";
  std::string rms;
  const auto find_fit = [&](const std::vector<MapMarkerFit>& fits, const char* name) {
    for (const MapMarkerFit& fit : fits) {
      if (fit.detection != detection) continue;
      status = name;
      rms = csv_number(fit.reprojection_rms_px);
    }
  };
  if (report.pose) {
    find_fit(report.pose->used, "used");
    find_fit(report.pose->rejected, "rejected");
  }
  const MapMarker* marker = map.find(*m.family, m.id);
  std::vector<std::string> cells = {std::string(m.family->name()), std::to_string(m.id), status,
                                    rms, marker ? metadata_json(*marker).dump() : ""};
  for (const Eigen::Vector2d& c : m.corners_px) {
    cells.push_back(csv_number(c.x()));
    cells.push_back(csv_number(c.y()));
  }
  cells.push_back("");  // error: markers come from a frame that was read
  return cells;
}

}  // namespace

std::vector<std::string> map_csv_header() {
  std::vector<std::string> header(std::begin(kFrameColumns), std::end(kFrameColumns));
  append_columns(header, pose_columns());
  header.insert(header.end(), std::begin(kMarkerColumns), std::end(kMarkerColumns));
  return header;
}

std::vector<std::vector<std::string>> map_csv_rows(const MapFrameReport& report,
                                                   const MarkerMap& map) {
  std::vector<std::string> frame_cells = {
      std::to_string(report.frame), report.source,
      csv_number(report.time_s),    report.pose ? "true" : "false",
      csv_number(report.detect_ms), csv_number(report.solve_ms)};
  std::vector<std::string> pose =
      report.pose ? pose_cells(*report.pose) : std::vector<std::string>(pose_columns().size());
  frame_cells.insert(frame_cells.end(), pose.begin(), pose.end());
  std::vector<std::vector<std::string>> rows;
  if (report.markers.empty()) {
    rows.push_back(frame_cells);
    rows.back().resize(map_csv_header().size());
    rows.back().back() = report.error;
    return rows;
  }
  for (std::size_t i = 0; i < report.markers.size(); ++i) {
    std::vector<std::string> row = frame_cells;
    const std::vector<std::string> marker = marker_cells(report, i, map);
    row.insert(row.end(), marker.begin(), marker.end());
    rows.push_back(std::move(row));
  }
  return rows;
}

nlohmann::json to_json(const MapFrameReport& report, const MarkerMap& map) {
  nlohmann::json not_in_map = nlohmann::json::array();
  for (const MarkerDetection& m : report.markers) {
    if (map.find(*m.family, m.id) != nullptr) continue;
    not_in_map.push_back(
        {{"family", std::string(m.family->name())}, {"id", m.id}, {"corners_px", corners_json(m)}});
  }
  nlohmann::json record = {{"frame", report.frame},
                           {"source", report.source},
                           {"time_s", report.time_s},
                           {"detected", report.pose.has_value()},
                           {"detect_ms", report.detect_ms},
                           {"solve_ms", report.solve_ms},
                           {"map", report.pose ? pose_json(report, map) : nlohmann::json()},
                           {"markers_not_in_map", std::move(not_in_map)}};
  if (!report.error.empty()) record["error"] = report.error;
  return record;
}

}  // namespace waymark::cli
