#pragma once
// The pose of a planar target from its 2-D/3-D correspondences, by minimising the reprojection
// error. A planar target seen by a pinhole has up to two poses that explain the image almost
// equally well (the planar ambiguity; Schweighofer & Pinz, PAMI 2006; Collins & Bartoli, IJCV
// 2014); both are computed and the one with the lower error wins, with both errors reported so
// a caller can tell when the choice is unsafe (few points, small target, far away).

#include <vector>

#include <Eigen/Core>

#include <waymark/core/camera.h>
#include <waymark/core/rigid3.h>

namespace waymark {

struct PlanarPoseOptions {
  // Levenberg-Marquardt refinement of the better closed-form (IPPE) solution; off only to
  // study the closed-form start. Default on.
  bool refine = true;
};

struct PlanarPose {
  Rigid3 camera_from_target;
  double reprojection_rms_px = 0;
  // The other closed-form solution of the planar ambiguity (unrefined) and its RMS; equal to
  // the best when the problem had only one. ambiguity_ratio = best / alternative RMS, in (0, 1]:
  // near 1 means the image cannot tell the two poses apart.
  Rigid3 alternative_camera_from_target;
  double alternative_reprojection_rms_px = 0;
  double ambiguity_ratio() const;
};

// points_in_target: z = 0 for every point (the target plane); at least 4 points, not all on a
// line. Pixels are distorted image positions (as detected); the camera model undistorts them.
// Throws InvalidArgument on mismatched sizes, fewer than 4 points or non-planar points.
PlanarPose solve_planar_pose(const Camera& camera,
                             const std::vector<Eigen::Vector3d>& points_in_target,
                             const std::vector<Eigen::Vector2d>& points_px,
                             const PlanarPoseOptions& options = {});

// RMS distance in pixels between points_px and the projections of points_in_target.
double reprojection_rms_px(const Camera& camera, const Rigid3& camera_from_target,
                           const std::vector<Eigen::Vector3d>& points_in_target,
                           const std::vector<Eigen::Vector2d>& points_px);

}  // namespace waymark
