#include <waymark/calib/check_report.h>

#include <cstdio>
#include <string>

#include <waymark/calib/advice.h>
#include <waymark/calib/view_detection.h>

namespace waymark {
namespace {

std::string format(const char* pattern, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, value);
  return buffer;
}

}  // namespace

nlohmann::json calibration_check_json(const CalibrationCheck& check) {
  nlohmann::json views = nlohmann::json::array();
  for (const ViewCheck& view : check.views) {
    views.push_back({{"source", view.source},
                     {"rms_px", view.rms_px},
                     {"distance_m", view.camera_from_board.translation_m().norm()},
                     {"tilt_deg", board_tilt_deg(view.camera_from_board)}});
  }
  return {{"rms_px", check.rms_px},
          {"max_view_rms_px", check.max_view_rms_px},
          {"views_checked", check.views.size()},
          {"views", views},
          {"frames_without_board", check.frames_without_board},
          {"unreadable_frames", check.unreadable_frames}};
}

void write_calibration_check_report(std::ostream& out, const CalibrationCheck& check) {
  out << "calibration checked on " << check.views.size()
      << " views: " << format("%.3f", check.rms_px) << " px RMS, worst view "
      << format("%.3f", check.max_view_rms_px) << " px\n";
  for (const ViewCheck& view : check.views) {
    out << "  " << format("%7.3f", view.rms_px) << " px  at "
        << format("%.2f", view.camera_from_board.translation_m().norm()) << " m  tilt "
        << format("%3.0f", board_tilt_deg(view.camera_from_board)) << " deg  " << view.source
        << "\n";
  }
  if (!check.frames_without_board.empty()) {
    out << "no board in " << check.frames_without_board.size() << " frames:";
    for (const std::string& source : check.frames_without_board) out << " " << source;
    out << "\n";
  }
  write_unreadable_frames(out, check.unreadable_frames);
}

}  // namespace waymark
