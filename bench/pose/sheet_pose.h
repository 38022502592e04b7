#pragma once
// The joint pose of a flat sheet of markers whose layout is known (the AGV section's sheet), from
// every marker's corners at once: waymark's map pose, or a peer's corners through
// cv::solvePnP as OpenCV's board pose does. Wrapped so the harness treats them alike, as
// pose_method.h does single-marker poses.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include <waymark/core/camera.h>
#include <waymark/core/rigid3.h>

#include "marker_method.h"

namespace waymark::bench {

// Markers 0 .. n-1 of one family, each of printed side side_m, lying in the sheet's plane
// (z = 0) upright, marker i centred on centres_on_sheet[i].
struct SheetLayout {
  std::string family;
  double side_m = 0;
  std::vector<Eigen::Vector3d> centres_on_sheet;
};

struct SheetPoseEstimate {
  Rigid3 camera_from_sheet;
  std::vector<Detection> markers;  // the layout's markers the pose was solved from
};
using SheetPoseFn = std::function<std::optional<SheetPoseEstimate>(const cv::Mat& gray)>;

struct SheetPoseMethod {
  std::string name;      // row name in the report
  std::string settings;  // what runs, printed in the report
  std::function<SheetPoseFn(const Camera& camera)> make;
};

// waymark::MarkerDetector (default options) and solve_map_pose (default options) on a marker map
// of the layout; the markers it used.
SheetPoseMethod waymark_sheet_pose_method(const SheetLayout& layout);
// `detector`'s corners of the layout's markers and cv::solvePnP (SOLVEPNP_ITERATIVE: a
// homography start, then Levenberg-Marquardt) on all of them, as cv::aruco::estimatePoseBoard
// does; every marker found is used (no rejection). nullopt for no marker of the layout.
SheetPoseMethod pnp_sheet_pose_method(const Method& detector, const std::string& name,
                                      const std::string& settings, const SheetLayout& layout);

// Where a marker's centre lies on the sheet, measured from its own corners with the sheet's pose
// held: each corner's ray meets the sheet's plane, and the centre is the mean of the four points
// (the corners of a square, in the plane's metric). nullopt when a ray misses the plane.
std::optional<Eigen::Vector3d> marker_centre_on_sheet(const Camera& camera,
                                                      const Rigid3& camera_from_sheet,
                                                      const Quad& corners_px);

}  // namespace waymark::bench
