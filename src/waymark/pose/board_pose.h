#pragma once
// The joint pose of a board of markers (boards/board_detector.h) from all its points at once:
// camera_from_board by solve_planar_pose (both solutions of the planar ambiguity, refined through
// the distortion model), with the markers that do not fit it left out. A marker read with a wrong
// id, or one whose corners a reflection or a cover pulled, predicts its points squares away or
// pixels off; so after each solve, the marker whose own corners lie farthest from the pose's
// projection of them is rejected when that distance exceeds max_marker_error_px, with the points
// no other marker supports, and the pose is solved again.

#include <optional>
#include <vector>

#include <waymark/boards/board_detector.h>
#include <waymark/core/camera.h>
#include <waymark/pose/planar_pose.h>

namespace waymark {

struct BoardPoseOptions {
  // A marker whose corners lie farther than this from the joint pose's projection of them (the
  // largest of its four distances) is rejected. The detector's corners are good to a few
  // tenths of a pixel, a wrong id is off by a square; raise it for heavy blur or a board
  // that is not flat. Pixels, > 0, default 3.
  double max_marker_error_px = 3;
  PlanarPoseOptions planar;

  // Throws InvalidArgument naming the bad field.
  void validate() const;
};

struct BoardPose {
  PlanarPose pose;  // camera_from_target is camera_from_board
  int points_used = 0;
  std::vector<int> used_marker_ids;      // ascending
  std::vector<int> rejected_marker_ids;  // ascending
};

// nullopt when fewer than 4 points (or all on a line) remain: nothing to solve, not an error.
std::optional<BoardPose> solve_board_pose(const Camera& camera, const BoardDetection& detection,
                                          const BoardPoseOptions& options = {});

}  // namespace waymark
