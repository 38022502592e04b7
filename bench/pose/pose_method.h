#pragma once
// A single-marker pose estimator under test: waymark (its detector and solve_marker_pose) or a
// peer (its detector and its own or OpenCV's pose solver), wrapped so the harness treats them
// alike: one grayscale frame in, camera_from_marker of every marker found out, in waymark's
// marker frame (docs/ARCHITECTURE.md: origin at the printed square's centre, x right, y up as
// printed, z out of the face) and the camera frame of OpenCV. Each wrapper converts its peer's
// frame and pixel convention (pose_method.cc says how, the report checks it on clean renders).

#include <functional>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include <waymark/core/camera.h>
#include <waymark/core/rigid3.h>

namespace waymark::bench {

struct MarkerPoseEstimate {
  int id = 0;
  Rigid3 camera_from_marker;
  bool ambiguous = false;  // waymark's MarkerPose::ambiguous; peers report no such flag
};
using PoseFn = std::function<std::vector<MarkerPoseEstimate>(const cv::Mat& gray)>;

struct PoseMethod {
  std::string name;      // row name in the report
  std::string settings;  // what runs, printed in the report
  std::function<bool(const std::string& family)> reads;
  // The estimator for markers of one family, printed side side_m (metres, marker_geometry.h's
  // marker size), seen by `camera` (an ideal pinhole here).
  std::function<PoseFn(const std::string& family, const Camera& camera, double side_m)> make;
};

// waymark::MarkerDetector (default options, the one family) and solve_marker_pose (default
// options) on each detection; the best solution.
PoseMethod waymark_pose_method();
// libapriltag 3.3 at its defaults (quad_decimate 2, apriltag_detector.h) and its own
// estimate_tag_pose (homography, orthogonal iteration, the second minimum; the lower error).
PoseMethod apriltag_pose_method();
// libapriltag 3.3's corners (as above) and cv::solvePnP SOLVEPNP_IPPE_SQUARE on them.
PoseMethod apriltag_ippe_method();
// cv::aruco::detectMarkers at its defaults (or with CORNER_REFINE_SUBPIX, its most accurate
// corners) and cv::solvePnP SOLVEPNP_IPPE_SQUARE on its corners.
PoseMethod opencv_ippe_method(bool subpix);

// The five above, in the reports' order: waymark, apriltag, apriltag_ippe, opencv_ippe,
// opencv_subpix_ippe.
std::vector<PoseMethod> single_marker_pose_methods();

}  // namespace waymark::bench
