#pragma once
// What a calibration run tells its user: a machine-readable JSON summary (for scripts and CI)
// and a readable report (for a person at a terminal).
//
// JSON fields (units in the names; lists in the views' order):
//   image_width, image_height; model ("k1k2" | "k1k2p1p2k3" | "rational")
//   camera: {fx_px, fy_px, cx_px, cy_px, distortion: {k1, k2, p1, p2, k3, k4, k5, k6}}
//   std_dev: the same shape, one standard deviation of each (0 = not estimated)
//   rms_px; frames_read; views_found; views_used
//   views: [{source, corners, rms_px, tilt_deg, blur_px (null when not measured)}]   (the views
//          kept; corners: how many the view holds, fewer than the board's for a partial view)
//   rejected_views: [{source, rms_px, reason}]
//   frames_without_board: [source, ...]
//   coverage: {cols, rows, covered_cells, covered_fraction, empty_image_corners: [..],
//              map: ["#..#", ...]}
//   advice: [sentence, ...]

#include <ostream>

#include <nlohmann/json.hpp>

#include <waymark/calib/calibrate_images.h>

namespace waymark {

nlohmann::json calibration_json(const ImageCalibration& calibration);

// Several lines: the intrinsics with their standard deviations, the overall and per-view RMS,
// rejected views with reasons, the coverage summary and map, then the advice.
void write_calibration_report(std::ostream& out, const ImageCalibration& calibration);

}  // namespace waymark
