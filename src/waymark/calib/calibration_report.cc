#include <waymark/calib/calibration_report.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include <waymark/calib/advice.h>
#include <waymark/calib/view_detection.h>

namespace waymark {
namespace {

nlohmann::json distortion_json(const Distortion& d) {
  return {{"k1", d.k1}, {"k2", d.k2}, {"p1", d.p1}, {"p2", d.p2},
          {"k3", d.k3}, {"k4", d.k4}, {"k5", d.k5}, {"k6", d.k6}};
}

std::string format(const char* pattern, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, value);
  return buffer;
}

// "fx  812.31 px  +- 0.42" ; the standard deviation is left out when not estimated.
void parameter_line(std::ostream& out, const char* name, double value, double std_dev,
                    const char* unit) {
  out << "  " << name << " " << format("%12.6g", value) << unit;
  if (std_dev > 0) out << "  +- " << format("%.3g", std_dev);
  out << "\n";
}

}  // namespace

nlohmann::json calibration_json(const ImageCalibration& calibration) {
  const CameraFit& fit = calibration.calibration.fit;
  const Camera& camera = fit.camera;
  const IntrinsicsStdDev& s = fit.std_dev;
  const DetectedViews& detected = calibration.detected;
  nlohmann::json views = nlohmann::json::array();
  for (const ViewFit& view : fit.views) {
    const double blur = detected.views[view.view_index].blur_px;
    views.push_back({{"source", view.source},
                     {"corners", detected.views[view.view_index].corners_px.size()},
                     {"rms_px", view.rms_px},
                     {"tilt_deg", board_tilt_deg(view.camera_from_board)},
                     {"blur_px", blur >= 0 ? nlohmann::json(blur) : nlohmann::json(nullptr)}});
  }
  nlohmann::json rejected = nlohmann::json::array();
  for (const RejectedView& view : calibration.calibration.rejected) {
    rejected.push_back({{"source", view.source}, {"rms_px", view.rms_px}, {"reason", view.reason}});
  }
  const CoverageMap& coverage = calibration.coverage;
  return {
      {"image_width", camera.width_px()},
      {"image_height", camera.height_px()},
      {"model", to_string(fit.model)},
      {"camera",
       {{"fx_px", camera.fx_px()},
        {"fy_px", camera.fy_px()},
        {"cx_px", camera.cx_px()},
        {"cy_px", camera.cy_px()},
        {"distortion", distortion_json(camera.distortion())}}},
      {"std_dev",
       {{"fx_px", s.fx_px},
        {"fy_px", s.fy_px},
        {"cx_px", s.cx_px},
        {"cy_px", s.cy_px},
        {"distortion", distortion_json(s.distortion)}}},
      {"rms_px", fit.rms_px},
      {"frames_read", detected.views.size() + detected.frames_without_board.size() +
                          detected.unreadable_frames.size()},
      {"views_found", detected.views.size()},
      {"views_used", fit.views.size()},
      {"views", views},
      {"rejected_views", rejected},
      {"frames_without_board", detected.frames_without_board},
      {"unreadable_frames", detected.unreadable_frames},
      {"coverage",
       {{"cols", coverage.cols()},
        {"rows", coverage.rows()},
        {"covered_cells", coverage.covered_cells()},
        {"covered_fraction", coverage.covered_fraction()},
        {"empty_image_corners", coverage.empty_image_corners()},
        {"map", coverage.text_map()}}},
      {"advice", calibration.advice},
  };
}

void write_calibration_report(std::ostream& out, const ImageCalibration& calibration) {
  const CameraFit& fit = calibration.calibration.fit;
  const Camera& camera = fit.camera;
  const IntrinsicsStdDev& s = fit.std_dev;
  const Distortion& d = camera.distortion();
  const Distortion& sd = s.distortion;
  const DetectedViews& detected = calibration.detected;
  out << "calibration of a " << camera.width_px() << "x" << camera.height_px() << " camera, model "
      << to_string(fit.model) << ", from " << fit.views.size() << " views ("
      << detected.views.size() << " with a board of "
      << detected.views.size() + detected.frames_without_board.size() +
             detected.unreadable_frames.size()
      << " frames)\n";
  parameter_line(out, "fx", camera.fx_px(), s.fx_px, " px");
  parameter_line(out, "fy", camera.fy_px(), s.fy_px, " px");
  parameter_line(out, "cx", camera.cx_px(), s.cx_px, " px");
  parameter_line(out, "cy", camera.cy_px(), s.cy_px, " px");
  const std::vector<std::string> names = estimated_parameter_names(fit.model);
  const double values[] = {d.k1, d.k2, d.p1, d.p2, d.k3, d.k4, d.k5, d.k6};
  const double std_devs[] = {sd.k1, sd.k2, sd.p1, sd.p2, sd.k3, sd.k4, sd.k5, sd.k6};
  const char* all_names[] = {"k1", "k2", "p1", "p2", "k3", "k4", "k5", "k6"};
  for (int i = 0; i < 8; ++i) {
    if (std::find(names.begin(), names.end(), all_names[i]) == names.end()) continue;
    parameter_line(out, all_names[i], values[i], std_devs[i], "");
  }
  out << "reprojection error: " << format("%.3f", fit.rms_px) << " px RMS over all views\n";
  for (const ViewFit& view : fit.views) {
    out << "  " << format("%7.3f", view.rms_px) << " px  tilt "
        << format("%3.0f", board_tilt_deg(view.camera_from_board)) << " deg  "
        << format("%3.0f", static_cast<double>(detected.views[view.view_index].corners_px.size()))
        << " corners";
    const double blur = detected.views[view.view_index].blur_px;
    if (blur >= 0) out << "  blur " << format("%.1f", blur) << " px";
    out << "  " << view.source << "\n";
  }
  for (const RejectedView& view : calibration.calibration.rejected) {
    out << "rejected " << view.source << ": " << view.reason << "\n";
  }
  if (!detected.frames_without_board.empty()) {
    out << "no board in " << detected.frames_without_board.size() << " frames:";
    for (const std::string& source : detected.frames_without_board) out << " " << source;
    out << "\n";
  }
  write_unreadable_frames(out, detected.unreadable_frames);
  out << "coverage: " << calibration.coverage.summary() << "\n";
  for (const std::string& line : calibration.coverage.text_map()) out << "  " << line << "\n";
  out << "advice:\n";
  for (const std::string& line : calibration.advice) out << "  - " << line << "\n";
}

}  // namespace waymark
