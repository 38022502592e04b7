#pragma once
// The renderer's ground truth as JSON, the form ground_truth.json (sim/scene_file.h) and the
// benchmarks store it in.

#include <vector>

#include <nlohmann/json.hpp>

#include <waymark/sim/renderer.h>

namespace waymark {

// {"name": ..., "keypoints_px": [[x, y], ...], "keypoint_visible": [...], "rvec": [...],
//  "tvec_m": [...]}; a keypoint without projection (NaN) is written as null.
nlohmann::json target_truth_json(const TargetTruth& truth);

// [target_truth_json(t) for each t]
nlohmann::json targets_truth_json(const std::vector<TargetTruth>& truth);

}  // namespace waymark
