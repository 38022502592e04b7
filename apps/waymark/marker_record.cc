#include "marker_record.h"

#include <string_view>

#include <waymark/io/result_writer.h>

namespace waymark::cli {
namespace {

constexpr std::string_view kCornerNames[] = {"top_left", "top_right", "bottom_right",
                                             "bottom_left"};

}  // namespace

nlohmann::json to_json(const MarkerFrameReport& report) {
  nlohmann::json markers = nlohmann::json::array();
  for (const MarkerDetection& m : report.markers) {
    nlohmann::json corners = nlohmann::json::array();
    for (const Eigen::Vector2d& c : m.corners_px) corners.push_back({c.x(), c.y()});
    markers.push_back({{"family", std::string(m.family->name())},
                       {"id", m.id},
                       {"corners_px", std::move(corners)},
                       {"hamming", m.hamming},
                       {"margin", m.margin}});
  }
  nlohmann::json record = {{"frame", report.frame},         {"source", report.source},
                           {"time_s", report.time_s},       {"detected", !report.markers.empty()},
                           {"detect_ms", report.detect_ms}, {"markers", std::move(markers)}};
  if (!report.error.empty()) record["error"] = report.error;
  return record;
}

std::vector<std::string> marker_csv_header() {
  std::vector<std::string> header = {"frame",  "source", "time_s",  "detected", "detect_ms",
                                     "family", "id",     "hamming", "margin"};
  for (const std::string_view corner : kCornerNames) {
    header.push_back(std::string(corner) + "_x_px");
    header.push_back(std::string(corner) + "_y_px");
  }
  header.push_back("error");
  return header;
}

std::vector<std::vector<std::string>> marker_csv_rows(const MarkerFrameReport& report) {
  const std::vector<std::string> frame_cells = {
      std::to_string(report.frame), report.source, csv_number(report.time_s),
      report.markers.empty() ? "false" : "true", csv_number(report.detect_ms)};
  std::vector<std::vector<std::string>> rows;
  if (report.markers.empty()) {
    rows.push_back(frame_cells);
    rows.back().resize(marker_csv_header().size());
    rows.back().back() = report.error;
    return rows;
  }
  for (const MarkerDetection& m : report.markers) {
    std::vector<std::string> row = frame_cells;
    row.push_back(std::string(m.family->name()));
    row.push_back(std::to_string(m.id));
    row.push_back(std::to_string(m.hamming));
    row.push_back(csv_number(m.margin));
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
