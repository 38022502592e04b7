#pragma once
// The per-frame record of a checkerboard run, in the field names the README documents:
// JSON (one object per frame) and the same content flattened into CSV columns.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <waymark/boards/checkerboard_detector.h>
#include <waymark/core/rigid3.h>

namespace waymark::cli {

struct BoardPoseReport {
  Rigid3 camera_from_board;
  double reprojection_rms_px = 0;
  Eigen::Vector2d centre_projected_px;  // the pose's origin projected into the image
  bool smoothed = false;
};

struct CheckerboardFrameReport {
  int frame = 0;
  std::string source;
  double time_s = 0;
  double detect_ms = 0;
  std::string target;
  std::optional<CheckerboardDetection> detection;
  std::optional<Eigen::Vector2d> centre_px;  // from the diagonals
  std::optional<BoardPoseReport> pose;
  std::string error;  // set when the frame could not be read (Frame::error); nothing else is
};

nlohmann::json to_json(const CheckerboardFrameReport& report);

// CSV: the header for a board of `corner_count` corners (with or without pose columns, the last
// column `error`) and a row in that header's order; cells of an undetected frame are empty.
std::vector<std::string> csv_header(int corner_count, bool with_pose);
std::vector<std::string> csv_row(const CheckerboardFrameReport& report, int corner_count,
                                 bool with_pose);

}  // namespace waymark::cli
