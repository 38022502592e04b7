// Section 2: calibration from sets of 20 rendered partial views of known intrinsics, waymark's
// (BoardDetector + calib) against cv::aruco::calibrateCameraCharuco on OpenCV's own corners.

#include <cmath>
#include <vector>

#include <waymark/boards/board_detector.h>
#include <waymark/calib/calibration.h>
#include <waymark/core/image_view.h>

#include "charuco_methods.h"
#include "sections.h"
#include "statistics.h"

namespace waymark::bench {
namespace {

constexpr int kViewsPerSet = 20;

int set_count(Mode mode) {
  switch (mode) {
    case Mode::kSmoke:
      return 1;
    case Mode::kQuick:
      return 2;
    case Mode::kFull:
      return 6;
  }
  return 6;
}

Eigen::Vector4d intrinsics(const Camera& camera) {
  return {camera.fx_px(), camera.fy_px(), camera.cx_px(), camera.cy_px()};
}

// waymark's calibration, as `waymark calibrate` makes it (views of 6 or more corners not on a
// line, outlier rejection on, model k1k2p1p2k3).
Eigen::Vector4d waymark_calibration(const std::vector<CharucoCorners>& found,
                                    const std::vector<Eigen::Vector3d>& corners_in_board,
                                    const Camera& truth) {
  std::vector<CalibrationView> views;
  for (std::size_t k = 0; k < found.size(); ++k) {
    CalibrationView view;
    view.source = "view" + std::to_string(k);
    for (const auto& [id, px] : found[k].px_by_id) {
      view.corners_px.push_back(px);
      view.corners_in_board_m.push_back(corners_in_board[id]);
    }
    if (has_enough_calibration_points(view.corners_in_board_m)) views.push_back(view);
  }
  return intrinsics(calibrate(views, truth.width_px(), truth.height_px()).fit.camera);
}

}  // namespace

nlohmann::json run_calibration(Mode mode, std::uint64_t seed, std::ostream& out) {
  const CharucoCalibrationViewSpec spec = bench_view_spec();
  const auto waymark = waymark_charuco_method(spec.board);
  const auto opencv = opencv_charuco_method(spec.board, false);
  const std::vector<Eigen::Vector3d> corners_in_board = charuco_corners_in_board(spec.board);
  const Eigen::Vector4d truth = intrinsics(spec.camera);
  const int views_per_set = mode == Mode::kSmoke ? 6 : kViewsPerSet;
  std::vector<Eigen::Vector4d> waymark_errors, opencv_errors;
  int partial_views = 0;
  for (int set = 0; set < set_count(mode); ++set) {
    std::vector<CharucoCorners> ours, theirs;
    for (int v = 0; v < views_per_set; ++v) {
      const CharucoCalibrationView view =
          random_charuco_calibration_view(spec, seed + 100000 + 1000 * set + v);
      partial_views += view.partial ? 1 : 0;
      ours.push_back(waymark->detect(view.rendered.gray, 1));
      theirs.push_back(opencv->detect(view.rendered.gray, 1));
    }
    waymark_errors.push_back(waymark_calibration(ours, corners_in_board, spec.camera) - truth);
    opencv_errors.push_back(
        opencv_calibrate_charuco(spec.board, theirs,
                                 cv::Size(spec.camera.width_px(), spec.camera.height_px())) -
        truth);
  }

  const int sets = static_cast<int>(waymark_errors.size());
  out << "## Calibration from partly visible ChArUco views\n\n"
      << sets << " sets of " << views_per_set << " views (" << partial_views
      << " of them partial) of the board above through the 1280x720 camera (fx 1000, fy 1003, "
         "cx 643.2, cy 357.9, k1 -0.25, k2 0.08); each method calibrates from its own corners "
         "with k1 k2 p1 p2 k3. Mean absolute error over the sets, px (largest in brackets).\n\n"
      << "| method | fx | fy | cx | cy |\n|---|---|---|---|---|\n";
  nlohmann::json cells = nlohmann::json::array();
  const char* names[] = {"fx", "fy", "cx", "cy"};
  for (const auto& [name, errors] :
       {std::pair<std::string, const std::vector<Eigen::Vector4d>*>{"waymark", &waymark_errors},
        {"opencv calibrateCameraCharuco", &opencv_errors}}) {
    nlohmann::json cell = {{"method", name}};
    out << "| " << name << " |";
    for (int p = 0; p < 4; ++p) {
      double sum = 0, largest = 0;
      std::vector<double> per_set;
      for (const Eigen::Vector4d& e : *errors) {
        sum += std::abs(e(p));
        largest = std::max(largest, std::abs(e(p)));
        per_set.push_back(e(p));
      }
      out << " " << fixed(sum / sets, 4) << " (" << fixed(largest, 4) << ") |";
      cell[std::string(names[p]) + "_mean_abs_error_px"] = sum / sets;
      cell[std::string(names[p]) + "_errors_px"] = per_set;
    }
    out << "\n";
    cells.push_back(cell);
  }
  out << "\n";
  return cells;
}

}  // namespace waymark::bench
