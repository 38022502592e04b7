#include "marker_record.h"

#include <iterator>
#include <string_view>

#include <waymark/io/result_writer.h>

#include "json_arrays.h"
#include "pose_fields.h"

namespace waymark::cli {
namespace {

constexpr std::string_view kCornerNames[] = {"top_left", "top_right", "bottom_right",
                                             "bottom_left"};

// The pose's columns, after the frame's and before the corners.
std::vector<std::string> pose_columns() {
  std::vector<std::string> columns = transform_columns();
  for (const char* name :
       {"distance_m", "reprojection_rms_px", "alternative_rvec_x", "alternative_rvec_y",
        "alternative_rvec_z", "alternative_tvec_x_m", "alternative_tvec_y_m",
        "alternative_tvec_z_m", "alternative_reprojection_rms_px", "alternative_refined",
        "ambiguous", "ambiguity_ratio"}) {
    columns.emplace_back(name);
  }
  append_columns(columns, sigma_columns());
  return columns;
}

void add_pose(nlohmann::json& marker, const MarkerPose& pose) {
  const Rigid3& best = pose.best.camera_from_marker;
  const Rigid3& other = pose.alternative.camera_from_marker;
  add_transform(marker, best);
  marker["distance_m"] = best.translation_m().norm();
  marker["reprojection_rms_px"] = pose.best.reprojection_rms_px;
  marker["alternative"] = {{"rvec", to_array(other.rvec())},
                           {"tvec_m", to_array(other.translation_m())},
                           {"reprojection_rms_px", pose.alternative.reprojection_rms_px},
                           {"refined", pose.alternative_refined}};
  marker["ambiguous"] = pose.ambiguous;
  marker["ambiguity_ratio"] = pose.ambiguity_ratio;
  add_sigma(marker, pose.sigma, pose.corner_sigma_px);
}

void append_pose_cells(std::vector<std::string>& row, const MarkerPose& pose) {
  const Rigid3& best = pose.best.camera_from_marker;
  const Rigid3& other = pose.alternative.camera_from_marker;
  append_transform_cells(row, best);
  row.push_back(csv_number(best.translation_m().norm()));
  row.push_back(csv_number(pose.best.reprojection_rms_px));
  append_numbers(row, other.rvec());
  append_numbers(row, other.translation_m());
  row.push_back(csv_number(pose.alternative.reprojection_rms_px));
  row.push_back(pose.alternative_refined ? "true" : "false");
  row.push_back(pose.ambiguous ? "true" : "false");
  row.push_back(csv_number(pose.ambiguity_ratio));
  append_sigma_cells(row, pose.sigma, pose.corner_sigma_px);
}

}  // namespace

nlohmann::json to_json(const MarkerFrameReport& report, bool with_pose) {
  nlohmann::json markers = nlohmann::json::array();
  for (std::size_t i = 0; i < report.markers.size(); ++i) {
    const MarkerDetection& m = report.markers[i];
    nlohmann::json corners = nlohmann::json::array();
    for (const Eigen::Vector2d& c : m.corners_px) corners.push_back({c.x(), c.y()});
    nlohmann::json marker = {{"family", std::string(m.family->name())},
                             {"id", m.id},
                             {"corners_px", std::move(corners)},
                             {"hamming", m.hamming},
                             {"margin", m.margin}};
    if (with_pose) add_pose(marker, report.poses.at(i));
    markers.push_back(std::move(marker));
  }
  nlohmann::json record = {{"frame", report.frame},         {"source", report.source},
                           {"time_s", report.time_s},       {"detected", !report.markers.empty()},
                           {"detect_ms", report.detect_ms}, {"markers", std::move(markers)}};
  if (with_pose) record["solve_ms"] = report.solve_ms;
  if (!report.error.empty()) record["error"] = report.error;
  return record;
}

std::vector<std::string> marker_csv_header(bool with_pose) {
  std::vector<std::string> header = {"frame",  "source", "time_s",  "detected", "detect_ms",
                                     "family", "id",     "hamming", "margin"};
  if (with_pose) {
    header.insert(header.begin() + 5, "solve_ms");
    append_columns(header, pose_columns());
  }
  for (const std::string_view corner : kCornerNames) {
    header.push_back(std::string(corner) + "_x_px");
    header.push_back(std::string(corner) + "_y_px");
  }
  header.push_back("error");
  return header;
}

std::vector<std::vector<std::string>> marker_csv_rows(const MarkerFrameReport& report,
                                                      bool with_pose) {
  std::vector<std::string> frame_cells = {
      std::to_string(report.frame), report.source, csv_number(report.time_s),
      report.markers.empty() ? "false" : "true", csv_number(report.detect_ms)};
  if (with_pose) frame_cells.push_back(csv_number(report.solve_ms));
  std::vector<std::vector<std::string>> rows;
  if (report.markers.empty()) {
    rows.push_back(frame_cells);
    rows.back().resize(marker_csv_header(with_pose).size());
    rows.back().back() = report.error;
    return rows;
  }
  for (std::size_t i = 0; i < report.markers.size(); ++i) {
    const MarkerDetection& m = report.markers[i];
    std::vector<std::string> row = frame_cells;
    row.push_back(std::string(m.family->name()));
    row.push_back(std::to_string(m.id));
    row.push_back(std::to_string(m.hamming));
    row.push_back(csv_number(m.margin));
    if (with_pose) append_pose_cells(row, report.poses.at(i));
    for (const Eigen::Vector2d& c : m.corners_px) {
      row.push_back(csv_number(c.x()));
      row.push_back(csv_number(c.y()));
    }
    row.push_back("");  // error: markers come from a frame that was read
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace waymark::cli
