#pragma once
// Test helper (not installed): a checkerboard at a chosen pose, drawn by sim's renderer (the one
// renderer every test and benchmark uses), with exact ground truth. Where sim/checkerboard_views.h
// draws random views, this places the board exactly where a test needs it: turned in the image,
// tilted about a chosen axis, off centre, cut by the image edge.

#include <cmath>
#include <numbers>
#include <vector>

#include <Eigen/Geometry>

#include <waymark/boards/checkerboard.h>
#include <waymark/sim/renderer.h>
#include <waymark/sim/scene.h>

namespace waymark::test {

struct BoardView {
  CheckerboardGrid grid{9, 6};
  double square_m = 0.03;
  double margin_squares = 1.0;
  int width = 640;
  int height = 480;
  double focal_px = 600;
  double distance_m = 0.5;  // along the optical axis to the board centre
  Eigen::Vector2d centre_offset_m = Eigen::Vector2d::Zero();  // board centre, x right, y down
  double roll_deg = 0;                                        // in-image rotation of the board
  double tilt_deg = 0;        // rotation of the board about its own vertical axis
  double tilt_axis_deg = 90;  // direction (in the board plane) of the tilt axis
};

struct RenderedBoard {
  cv::Mat gray;
  std::vector<Eigen::Vector2d> corners_px;  // ground truth, printed order
};

inline RenderedBoard render_board(const BoardView& view) {
  constexpr double kRadPerDeg = std::numbers::pi / 180;
  // Camera from board: face the camera (board y up = camera -y, board z toward the camera),
  // tilt about an in-plane axis, then roll about the optical axis.
  const Eigen::Matrix3d facing = Eigen::Vector3d(1, -1, -1).asDiagonal();
  const Eigen::Vector3d tilt_axis(std::cos(view.tilt_axis_deg * kRadPerDeg),
                                  std::sin(view.tilt_axis_deg * kRadPerDeg), 0);
  const Eigen::Matrix3d rotation =
      Eigen::AngleAxisd(view.roll_deg * kRadPerDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
      facing * Eigen::AngleAxisd(view.tilt_deg * kRadPerDeg, tilt_axis).toRotationMatrix();
  const Eigen::Vector3d translation(view.centre_offset_m.x(), view.centre_offset_m.y(),
                                    view.distance_m);

  Scene scene;
  scene.camera = Camera(view.focal_px, view.focal_px, 0.5 * (view.width - 1),
                        0.5 * (view.height - 1), view.width, view.height);
  // Print pixels of about a tenth of a square: the renderer integrates each pixel exactly, so
  // the print's resolution only has to hold the squares' edges.
  const Checkerboard board(view.grid, view.square_m);
  scene.targets.push_back({"board", board.print(16, view.margin_squares),
                           Rigid3(Eigen::Quaterniond(rotation), translation)});
  // A mid grey wall, so the white margin (when not cut) stands out from it.
  scene.background.grey = 110;
  const RenderedImage rendered = render(scene, 1);
  return {rendered.gray, rendered.truth[0].keypoints_px};
}

// Root-mean-square distance between corresponding points.
inline double rmse_px(const std::vector<Eigen::Vector2d>& a,
                      const std::vector<Eigen::Vector2d>& b) {
  double sum = 0;
  for (std::size_t k = 0; k < a.size(); ++k) sum += (a[k] - b[k]).squaredNorm();
  return std::sqrt(sum / a.size());
}

}  // namespace waymark::test
