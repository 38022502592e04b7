#include <waymark/pose/board_pose.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>

#include <Eigen/Eigenvalues>

#include <waymark/core/error.h>

namespace waymark {
namespace {

bool supported(const BoardPoint& point, const std::set<int>& rejected) {
  return std::any_of(point.marker_ids.begin(), point.marker_ids.end(),
                     [&](int id) { return id >= 0 && rejected.count(id) == 0; });
}

// True when the points span the plane (not all on one line), so a pose is determined.
bool spans_plane(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Eigen::Vector3d& p : points) mean += p.head<2>();
  mean /= static_cast<double>(points.size());
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector2d d = p.head<2>() - mean;
    scatter += d * d.transpose();
  }
  const Eigen::Vector2d eigenvalues =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(scatter).eigenvalues();
  // The thinner spread under a thousandth of the wider: a line, up to rounding.
  return eigenvalues[0] > 1e-6 * eigenvalues[1] && eigenvalues[1] > 0;
}

// The largest distance between a marker's corners and the pose's projection of them, px.
double marker_error_px(const Camera& camera, const Rigid3& camera_from_board,
                       const BoardMarker& marker) {
  double worst = 0;
  for (int k = 0; k < 4; ++k) {
    const std::optional<Eigen::Vector2d> projected =
        camera.project(camera_from_board * marker.corners_in_board[k]);
    if (!projected) return std::numeric_limits<double>::infinity();
    worst = std::max(worst, (*projected - marker.detection.corners_px[k]).norm());
  }
  return worst;
}

}  // namespace

void BoardPoseOptions::validate() const {
  if (!(max_marker_error_px > 0) || !std::isfinite(max_marker_error_px)) {
    throw InvalidArgument("board pose: max_marker_error_px must be positive, got " +
                          std::to_string(max_marker_error_px));
  }
}

std::optional<BoardPose> solve_board_pose(const Camera& camera, const BoardDetection& detection,
                                          const BoardPoseOptions& options) {
  options.validate();
  std::set<int> rejected;
  for (;;) {
    std::vector<Eigen::Vector3d> in_board;
    std::vector<Eigen::Vector2d> px;
    for (const BoardPoint& point : detection.points) {
      if (!supported(point, rejected)) continue;
      in_board.push_back(point.in_board);
      px.push_back(point.px);
    }
    if (in_board.size() < 4 || !spans_plane(in_board)) return std::nullopt;
    BoardPose result;
    result.pose = solve_planar_pose(camera, in_board, px, options.planar);
    result.points_used = static_cast<int>(in_board.size());
    const BoardMarker* worst = nullptr;
    double worst_px = options.max_marker_error_px;
    for (const BoardMarker& marker : detection.markers) {
      if (rejected.count(marker.detection.id) > 0) continue;
      const double error_px = marker_error_px(camera, result.pose.camera_from_target, marker);
      if (error_px > worst_px) {
        worst_px = error_px;
        worst = &marker;
      }
    }
    if (worst) {
      rejected.insert(worst->detection.id);
      continue;
    }
    for (const BoardMarker& marker : detection.markers) {
      if (rejected.count(marker.detection.id) == 0)
        result.used_marker_ids.push_back(marker.detection.id);
    }
    result.rejected_marker_ids.assign(rejected.begin(), rejected.end());
    return result;
  }
}

}  // namespace waymark
