#pragma once
// Test helper (not installed): varied, seeded poses of a checkerboard in front of a camera,
// each keeping the whole board inside the image, and the exactly projected corners. The poses
// are what a careful person takes for a calibration: the board large in the image, over all
// of it, tilted 40 to 60 degrees about random in-plane axes (the strong perspective that pins
// down focal length and principal point), rolled a little.

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <Eigen/Geometry>

#include <waymark/boards/checkerboard.h>
#include <waymark/calib/camera_fit.h>
#include <waymark/core/camera.h>
#include <waymark/core/rigid3.h>

namespace waymark::test {

// A 1280x720 camera with a realistic barrel distortion.
inline Camera truth_camera() {
  Distortion d;
  d.k1 = -0.25;
  d.k2 = 0.08;
  return Camera(1000.0, 1003.0, 643.2, 357.9, 1280, 720, d);
}

inline std::vector<Eigen::Vector2d> project_all(const Camera& camera,
                                                const Rigid3& camera_from_board,
                                                const Checkerboard& board) {
  std::vector<Eigen::Vector2d> out;
  for (const Eigen::Vector3d& p : board.corners_in_board()) {
    const auto pixel = camera.project(camera_from_board * p);
    out.push_back(pixel ? *pixel : Eigen::Vector2d(-1e9, -1e9));
  }
  return out;
}

// `count` poses with every corner at least `margin_px` inside the image.
inline std::vector<Rigid3> varied_poses(const Camera& camera, const Checkerboard& board, int count,
                                        std::mt19937_64& rng, double margin_px = 12) {
  const double deg = std::numbers::pi / 180;
  std::uniform_real_distribution<double> unit(0, 1);
  const double board_width_m = (board.grid().cols + 1) * board.square_m();
  // Facing the camera: board x = camera x, board y up = camera -y, board z toward the camera.
  const Eigen::Matrix3d facing = Eigen::Vector3d(1, -1, -1).asDiagonal();
  std::vector<Rigid3> poses;
  while (static_cast<int>(poses.size()) < count) {
    // The board spans 60..100 % of the image width when seen face on.
    const double span = 0.6 + 0.4 * unit(rng);
    const double distance_m = camera.fx_px() * board_width_m / (span * camera.width_px());
    const Eigen::Vector2d centre_px(camera.width_px() * (0.15 + 0.7 * unit(rng)),
                                    camera.height_px() * (0.15 + 0.7 * unit(rng)));
    const Eigen::Vector3d ray = camera.ray(centre_px);
    const double axis_deg = 360 * unit(rng);
    const double tilt_deg = 40 + 20 * unit(rng);
    const double roll_deg = -30 + 60 * unit(rng);
    const Eigen::Vector3d tilt_axis(std::cos(axis_deg * deg), std::sin(axis_deg * deg), 0);
    const Eigen::Matrix3d rotation =
        Eigen::AngleAxisd(roll_deg * deg, Eigen::Vector3d::UnitZ()).toRotationMatrix() * facing *
        Eigen::AngleAxisd(tilt_deg * deg, tilt_axis).toRotationMatrix();
    const Rigid3 pose(Eigen::Quaterniond(rotation), ray * (distance_m / ray.z()));
    bool inside = true;
    for (const Eigen::Vector2d& p : project_all(camera, pose, board)) {
      inside = inside && p.x() >= margin_px && p.y() >= margin_px &&
               p.x() <= camera.width_px() - 1 - margin_px &&
               p.y() <= camera.height_px() - 1 - margin_px;
    }
    if (inside) poses.push_back(pose);
  }
  return poses;
}

// Views of the board at `poses` with seeded Gaussian noise of `noise_px` on each coordinate.
inline std::vector<CalibrationView> noisy_views(const Camera& camera, const Checkerboard& board,
                                                const std::vector<Rigid3>& poses, double noise_px,
                                                std::mt19937_64& rng) {
  std::normal_distribution<double> noise(0, noise_px);
  std::vector<CalibrationView> views;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    CalibrationView view;
    view.source = "view" + std::to_string(k);
    for (const Eigen::Vector2d& p : project_all(camera, poses[k], board)) {
      view.corners_px.push_back(p + Eigen::Vector2d(noise(rng), noise(rng)));
    }
    view.corners_in_board_m = board.corners_in_board();
    views.push_back(view);
  }
  return views;
}

}  // namespace waymark::test
