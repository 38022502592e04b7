#pragma once
// What check-calibration tells its user: JSON on stdout, a readable report on stderr.
//
// JSON fields: rms_px, max_view_rms_px, views_checked,
//   views: [{source, rms_px, distance_m, tilt_deg}], frames_without_board: [source, ...]

#include <ostream>

#include <nlohmann/json.hpp>

#include <waymark/calib/check_calibration.h>

namespace waymark {

nlohmann::json calibration_check_json(const CalibrationCheck& check);
void write_calibration_check_report(std::ostream& out, const CalibrationCheck& check);

}  // namespace waymark
