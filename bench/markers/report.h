#pragma once
// Turns the per-frame results into the numbers we quote: a markdown table per bucket, waymark's
// speed against the faster peer at its default settings, and a JSON document with the summary
// and every frame.

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "runner.h"

namespace waymark::bench {

struct CellStats {
  int frames = 0;
  int markers = 0;
  int correct = 0;
  int false_positives = 0;
  int unsearched_markers = 0;             // markers in view of families not searched
  int false_positives_on_unsearched = 0;  // false positives centred on one of them
  double detection_rate = 0;              // correct / markers (NaN without markers)
  double corner_rmse_px = 0;  // over every corner of the correct detections (NaN when none)
  double corner_median_px = 0;
  Eigen::Vector2d mean_offset_px = Eigen::Vector2d::Zero();  // mean (detected - truth)
  double ms_median = 0;  // median over the frames of each frame's median time
  int errors = 0;
};

CellStats compute_stats(const Cell& cell);

// The peers whose default configuration the aims compare with.
inline const std::vector<std::string> kDefaultPeers = {"apriltag_d2", "opencv"};

// How many times faster `method` is than the faster of kDefaultPeers in the same bucket
// (> 1: faster), and which peer that is; nullopt when the method or no such peer ran. Each peer
// is compared on the frames both ran on (the median time of each over those), so a peer that
// reads only some of a bucket's frames (OpenCV on ViSP's renders) is timed on the same frames.
std::optional<std::pair<double, std::string>> speed_ratio(const std::vector<Cell>& cells,
                                                          const std::string& method);

// The method that photo buckets (no corner truth) compare every method's corners with.
inline const std::string kPhotoReference = "opencv";

// A photo bucket's agreement of `cell` with `reference`: for every marker both found once in a
// frame (same family and id), the distance between their corners, px.
std::vector<double> corner_distances(const Cell& cell, const Cell& reference);

// One markdown table for the cells of one bucket (as run_bucket returns them), then the speed
// line of `ratio_method`. A photo bucket's table counts the printed markers found and gives the
// median corner distance to kPhotoReference instead of errors against a truth.
void print_markdown(std::ostream& out, const std::vector<Cell>& cells,
                    const std::string& ratio_method);

nlohmann::json cells_to_json(const std::vector<Cell>& cells, const std::string& ratio_method);

}  // namespace waymark::bench
