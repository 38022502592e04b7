#include "checkerboard_record.h"

#include <waymark/io/result_writer.h>

#include "json_arrays.h"

namespace waymark::cli {
namespace {

constexpr const char* kPoseColumns[] = {"rvec_x",
                                        "rvec_y",
                                        "rvec_z",
                                        "tvec_x_m",
                                        "tvec_y_m",
                                        "tvec_z_m",
                                        "quaternion_w",
                                        "quaternion_x",
                                        "quaternion_y",
                                        "quaternion_z",
                                        "roll_deg",
                                        "pitch_deg",
                                        "yaw_deg",
                                        "distance_m",
                                        "centre_projected_x_px",
                                        "centre_projected_y_px",
                                        "reprojection_rms_px",
                                        "smoothed"};

}  // namespace

nlohmann::json to_json(const CheckerboardFrameReport& report) {
  nlohmann::json record = {
      {"frame", report.frame},         {"source", report.source},
      {"time_s", report.time_s},       {"detected", report.detection.has_value()},
      {"detect_ms", report.detect_ms}, {"boards", nlohmann::json::array()}};
  if (!report.error.empty()) record["error"] = report.error;
  if (!report.detection) return record;
  const CheckerboardDetection& d = *report.detection;
  nlohmann::json board = {{"target", report.target},
                          {"orientation_ambiguous", d.orientation_ambiguous}};
  nlohmann::json corners = nlohmann::json::array();
  for (const auto& c : d.corners_px) corners.push_back(to_array(c));
  board["corners_px"] = std::move(corners);
  board["corner_quality"] = d.corner_quality;
  board["centre_px"] = report.centre_px ? to_array(*report.centre_px) : nlohmann::json();
  if (report.pose) {
    const BoardPoseReport& p = *report.pose;
    const Rigid3& t = p.camera_from_board;
    board["rvec"] = to_array(t.rvec());
    board["tvec_m"] = to_array(t.translation_m());
    board["quaternion_wxyz"] = to_array(t.quaternion_wxyz());
    board["rpy_deg"] = to_array(t.rpy_deg());
    board["distance_m"] = t.translation_m().norm();
    board["centre_projected_px"] = to_array(p.centre_projected_px);
    board["reprojection_rms_px"] = p.reprojection_rms_px;
    board["smoothed"] = p.smoothed;
  }
  record["boards"].push_back(std::move(board));
  return record;
}

std::vector<std::string> csv_header(int corner_count, bool with_pose) {
  std::vector<std::string> header = {"frame",       "source",     "time_s",
                                     "detected",    "detect_ms",  "orientation_ambiguous",
                                     "centre_x_px", "centre_y_px"};
  if (with_pose) header.insert(header.end(), std::begin(kPoseColumns), std::end(kPoseColumns));
  for (int i = 0; i < corner_count; ++i) {
    header.push_back("corner_" + std::to_string(i) + "_x_px");
    header.push_back("corner_" + std::to_string(i) + "_y_px");
  }
  header.push_back("error");
  return header;
}

std::vector<std::string> csv_row(const CheckerboardFrameReport& report, int corner_count,
                                 bool with_pose) {
  std::vector<std::string> row = {std::to_string(report.frame), report.source,
                                  csv_number(report.time_s), report.detection ? "true" : "false",
                                  csv_number(report.detect_ms)};
  const std::size_t width = csv_header(corner_count, with_pose).size();
  if (!report.detection) {
    row.resize(width);
    row.back() = report.error;
    return row;
  }
  row.push_back(report.detection->orientation_ambiguous ? "true" : "false");
  row.push_back(report.centre_px ? csv_number(report.centre_px->x()) : "");
  row.push_back(report.centre_px ? csv_number(report.centre_px->y()) : "");
  if (with_pose) {
    if (report.pose) {
      const Rigid3& t = report.pose->camera_from_board;
      for (double v : t.rvec()) row.push_back(csv_number(v));
      for (double v : t.translation_m()) row.push_back(csv_number(v));
      for (double v : t.quaternion_wxyz()) row.push_back(csv_number(v));
      for (double v : t.rpy_deg()) row.push_back(csv_number(v));
      row.push_back(csv_number(t.translation_m().norm()));
      row.push_back(csv_number(report.pose->centre_projected_px.x()));
      row.push_back(csv_number(report.pose->centre_projected_px.y()));
      row.push_back(csv_number(report.pose->reprojection_rms_px));
      row.push_back(report.pose->smoothed ? "true" : "false");
    } else {
      row.resize(row.size() + std::size(kPoseColumns));
    }
  }
  for (const auto& c : report.detection->corners_px) {
    row.push_back(csv_number(c.x()));
    row.push_back(csv_number(c.y()));
  }
  row.push_back("");  // error: a detection comes from a frame that was read
  return row;
}

}  // namespace waymark::cli
