#pragma once
// The pose of a planar target from its 2-D/3-D correspondences, by minimising the reprojection
// error. A planar target seen by a pinhole has up to two poses that explain the image almost
// equally well (the planar ambiguity; Schweighofer & Pinz, PAMI 2006; Collins & Bartoli, IJCV
// 2014); both are computed (IPPE), both refined, and the one with the lower error wins, with
// both errors reported so a caller can tell when the choice is unsafe (few points, small target,
// far away).

#include <vector>

#include <Eigen/Core>

#include <waymark/core/camera.h>
#include <waymark/core/rigid3.h>

namespace waymark {

struct PlanarPoseOptions {
  // Levenberg-Marquardt refinement of both closed-form (IPPE) solutions through the distortion
  // model; off only to study the closed-form start. Default on.
  bool refine = true;
};

struct PlanarPose {
  // The solution with the lower reprojection error, refined.
  Rigid3 camera_from_target;
  double reprojection_rms_px = 0;
  // The other solution of the planar ambiguity and its RMS; equal to the best when the problem
  // had only one. It is refined from its own closed-form start (alternative_refined); when that
  // refinement slides into the best's basin (its rotation ends within kCollapseAngleRad of the
  // best's), the closed-form solution is kept instead so the ambiguity stays visible, and
  // alternative_refined is false.
  Rigid3 alternative_camera_from_target;
  double alternative_reprojection_rms_px = 0;
  bool alternative_refined = false;
  // best / alternative RMS, in [0, 1]: near 1 means the image cannot tell the two poses apart.
  // 1 when the alternative fits exactly too (or there was only one solution).
  double ambiguity_ratio() const;

  // Two refined solutions whose rotations are closer than this (0.1 degree) are one minimum:
  // the two minima of the planar ambiguity lie degrees apart, mirrored about the line of sight.
  static constexpr double kCollapseAngleRad = 1.7e-3;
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
