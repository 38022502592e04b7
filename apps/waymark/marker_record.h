#pragma once
// The per-frame record of a square-marker run (`waymark detect --family`), in the field names the
// README documents: JSON (one object per frame, every marker in `markers`) and CSV (one row per
// marker; a frame without markers is one row with the marker cells empty, so a stream has no gaps).

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <waymark/detect/marker_detector.h>

namespace waymark::cli {

struct MarkerFrameReport {
  int frame = 0;
  std::string source;
  double time_s = 0;
  double detect_ms = 0;
  std::vector<MarkerDetection> markers;
  std::string error;  // set when the frame could not be read (Frame::error)
};

nlohmann::json to_json(const MarkerFrameReport& report);

std::vector<std::string> marker_csv_header();
// The rows of one frame, each in marker_csv_header()'s order.
std::vector<std::vector<std::string>> marker_csv_rows(const MarkerFrameReport& report);

}  // namespace waymark::cli
