#pragma once
// How far an estimated camera_from_marker lies from the truth, and whether it is the wrong one of
// the planar ambiguity's pair.

#include <Eigen/Core>

#include <waymark/core/camera.h>
#include <waymark/core/rigid3.h>

namespace waymark::bench {

struct PoseError {
  double translation_mm = 0;   // |t - t_true|
  double translation_pct = 0;  // of the distance |t_true|
  double rotation_deg = 0;     // angle of the rotation between the two
  // The signed error of the marker's centre across the line of sight, in pixels at the
  // marker's distance (camera x and y, fx dx / z, fy dy / z): its mean over many markers
  // reveals a pixel-convention error (half a pixel) that the noise hides in one pose.
  Eigen::Vector2d lateral_px = Eigen::Vector2d::Zero();
};
PoseError pose_error(const Camera& camera, const Rigid3& estimate, const Rigid3& truth);

// Whether the estimate's marker normal lies nearer the truth's normal mirrored about the line of
// sight than the truth's own: the signature of the other solution of the planar ambiguity
// (the two solutions' normals are symmetric about the line of sight), as opposed to an error
// from noise alone.
bool normal_is_mirrored(const Rigid3& estimate, const Rigid3& truth);

}  // namespace waymark::bench
