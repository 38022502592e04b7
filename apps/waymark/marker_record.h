#pragma once
// The per-frame record of a square-marker run (`waymark detect --family`, `waymark pose --target
// marker:...`), in the field names the README documents: JSON (one object per frame, every marker
// in `markers`) and CSV (one row per marker; a frame without markers is one row with the marker
// cells empty, so a stream has no gaps). With poses, each marker also carries its pose, the other
// solution of the planar ambiguity and the pose's standard deviations, and the frame its
// solve_ms.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <waymark/detect/marker_detector.h>
#include <waymark/pose/marker_pose.h>

namespace waymark::cli {

struct MarkerFrameReport {
  int frame = 0;
  std::string source;
  double time_s = 0;
  double detect_ms = 0;
  std::vector<MarkerDetection> markers;
  // With poses (waymark pose): one per marker, in the order of `markers`; empty without.
  std::vector<MarkerPose> poses;
  double solve_ms = 0;  // all of the frame's poses
  std::string error;    // set when the frame could not be read (Frame::error)
};

// with_pose: the pose fields and solve_ms are written (waymark pose), else only the detections.
nlohmann::json to_json(const MarkerFrameReport& report, bool with_pose = false);

std::vector<std::string> marker_csv_header(bool with_pose = false);
// The rows of one frame, each in marker_csv_header(with_pose)'s order.
std::vector<std::vector<std::string>> marker_csv_rows(const MarkerFrameReport& report,
                                                      bool with_pose = false);

}  // namespace waymark::cli
