// Section 2: calibration from sets of 20 rendered partial views of known intrinsics, waymark's
// (BoardDetector + calib) against cv::aruco::calibrateCameraCharuco on OpenCV's own corners.

#include <algorithm>
#include <cmath>
#include <memory>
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
      // Errors of a few hundredths of a pixel differ from set to set by as much: 20 sets make
      // the mean a fair comparison.
      return 20;
  }
  return 20;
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
  const std::vector<Eigen::Vector3d> corners_in_board = charuco_corners_in_board(spec.board);
  const cv::Size image_size(spec.camera.width_px(), spec.camera.height_px());
  const Eigen::Vector4d truth = intrinsics(spec.camera);
  // waymark first, then calibrateCameraCharuco on each way of taking OpenCV's corners.
  std::vector<std::unique_ptr<CharucoMethod>> methods;
  methods.push_back(waymark_charuco_method(spec.board));
  for (const OpenCvCorners corners :
       {OpenCvCorners::kAsReturned, OpenCvCorners::kHalfPixelCorrected,
        OpenCvCorners::kCornerSubPix}) {
    methods.push_back(opencv_charuco_method(spec.board, corners));
  }
  const int views_per_set = mode == Mode::kSmoke ? 6 : kViewsPerSet;
  // One more row after the methods: a control, calibrate() on the renderer's true corners (those
  // in the image), which shows what the fit itself adds.
  std::vector<std::vector<Eigen::Vector4d>> errors(methods.size() + 1);
  int partial_views = 0;
  for (int set = 0; set < set_count(mode); ++set) {
    std::vector<std::vector<CharucoCorners>> found(methods.size() + 1);
    for (int v = 0; v < views_per_set; ++v) {
      const CharucoCalibrationView view =
          random_charuco_calibration_view(spec, seed + 100000 + 1000 * set + v);
      partial_views += view.partial ? 1 : 0;
      for (std::size_t m = 0; m < methods.size(); ++m) {
        found[m].push_back(methods[m]->detect(view.rendered.gray, 1));
      }
      CharucoCorners true_corners;
      for (std::size_t id = 0; id < view.corners_px.size(); ++id) {
        if (view.corners_px[id]) true_corners.px_by_id[static_cast<int>(id)] = *view.corners_px[id];
      }
      found.back().push_back(true_corners);
    }
    errors[0].push_back(waymark_calibration(found[0], corners_in_board, spec.camera) - truth);
    errors.back().push_back(waymark_calibration(found.back(), corners_in_board, spec.camera) -
                            truth);
    for (std::size_t m = 1; m < methods.size(); ++m) {
      errors[m].push_back(opencv_calibrate_charuco(spec.board, found[m], image_size) - truth);
    }
  }

  const int sets = set_count(mode);
  out << "## Calibration from partly visible ChArUco views\n\n"
      << sets << " sets of " << views_per_set << " views (" << partial_views
      << " of them partial) of the board above through the 1280x720 camera (fx 1000, fy 1003, "
         "cx 643.2, cy 357.9, k1 -0.25, k2 0.08). waymark calibrates from its corners "
         "(calibrate(), as `waymark calibrate` does), OpenCV with calibrateCameraCharuco from "
         "its corners taken three ways; both with k1 k2 p1 p2 k3. Mean absolute error over the "
         "sets, px (largest in brackets).\n\n"
      << "| method | fx | fy | cx | cy |\n|---|---|---|---|---|\n";
  nlohmann::json cells = nlohmann::json::array();
  const char* names[] = {"fx", "fy", "cx", "cy"};
  for (std::size_t m = 0; m < errors.size(); ++m) {
    const std::string name = m == 0 ? std::string("waymark")
                             : m < methods.size()
                                 ? "calibrateCameraCharuco on " + methods[m]->name()
                                 : "control: calibrate() on the true corners";
    nlohmann::json cell = {{"method", name}};
    out << "| " << name << " |";
    for (int p = 0; p < 4; ++p) {
      double sum = 0, largest = 0;
      std::vector<double> per_set;
      for (const Eigen::Vector4d& e : errors[m]) {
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
