#pragma once
// The pose of one square marker from its four detected corners: camera_from_marker, both
// solutions of the planar ambiguity, whether the image can tell them apart, and a covariance.
//
// The marker frame is the one of marker_geometry.h (origin at the printed square's centre, x
// right, y up as printed, z out of the face); the corners are a MarkerDetection's corners_px
// (detect/marker_detector.h): the printed square's TL, TR, BR, BL as printed, distorted pixels.
//
// Ambiguity. A small, far or nearly frontal square has two poses, mirrored about the line of
// sight, whose projections differ by less than the corner noise; the noise then decides which
// fits better, and the better one is the wrong one about as often as not. `ambiguous` says so:
// use the pose only with other evidence (more markers, the previous frame, a known floor).
//
// Covariance (pose/pose_covariance.h): the 6x6 covariance of the best pose in (small rotation
// vector in the camera frame, rad; translation in the camera frame, m) from the corner noise.
// It is first-order and describes the best solution's own minimum: when `ambiguous`, the truth
// may be the other solution, which no covariance of one minimum covers.

#include <array>

#include <Eigen/Core>

#include <waymark/core/camera.h>
#include <waymark/core/rigid3.h>
#include <waymark/pose/pose_covariance.h>

namespace waymark {

struct MarkerPoseOptions {
  // Per-coordinate corner noise, pixels, used for the covariance and the ambiguity test. The
  // default is twice waymark's detector's per-coordinate corner error under varied rendered
  // conditions (0.068 px RMS distance, 0.048 px per coordinate; bench/README.md), which leaves
  // room for what renders lack (lens-model error, real blur). Measured with it
  // (marker_round_trip_test.cc): the truth within the covariance's 95 % bound for 97.4 % of the
  // unflagged markers under varied rendered conditions, 100 % on clean renders, whose corners are
  // better. Give the measured value when it is known (e.g. from check-calibration's residuals).
  // > 0, default 0.1.
  double corner_sigma_px = 0.1;
  // true (default): the sigma used is max(corner_sigma_px, the fit's own residual estimate
  // sqrt(SSR / (8 - 6))), so a detection worse than expected (blur, a corner pulled by an
  // occluder) widens the covariance, while a lucky small residual never narrows it: with only
  // 2 residual degrees of freedom the residual estimate alone is below half the true sigma in
  // 22 % of fits (P(chi2_2 < 1/2)), and the truth falls within the 95 % bound in only 62-66 %
  // of trials (marker_pose_test.cc, ResidualsAloneAreOverconfident); with the floor at the true
  // sigma, 95.9-96.4 %. false: corner_sigma_px exactly, for a caller who knows the noise (94.0 to
  // 95.5 % at 0.05 and 0.2 px).
  bool sigma_from_residuals = true;
  // The ambiguity test: the image cannot tell the two solutions apart when the alternative's
  // sum of squared corner residuals exceeds the best's by less than this many sigma^2 (the sigma
  // used). Why a gap and not the RMS ratio: the best can be the wrong one only when the right
  // minimum's own residual, sigma^2 times a chi-square with 8 - 6 = 2 dof, exceeds the gap, so
  // with an honest sigma P(wrong and not flagged) <= P(chi2_2 > gap) = exp(-gap / 2): 25 gives
  // 4e-6 per marker. The ratio knows no noise scale: in the seeded sweep of small, far, nearly
  // frontal markers (marker_pose_test.cc, MarkerPoseAmbiguity) wrong choices came with ratios
  // down to 0.02, where a ratio test would flag every marker, and exact corners give ratio 0
  // on a marker that the least noise flips. There, the largest gap of a wrong choice was 17.5
  // (8000 trials, sigma 0.05..0.3 px); every one is flagged. >= 0, default 25.
  double ambiguity_min_chi2 = 25;

  // Throws InvalidArgument naming the bad field.
  void validate() const;
};

struct MarkerPoseSolution {
  Rigid3 camera_from_marker;
  double reprojection_rms_px = 0;  // RMS corner distance, pixels
};

struct MarkerPose {
  MarkerPoseSolution best;         // the lower reprojection error, refined
  MarkerPoseSolution alternative;  // the other solution of the planar ambiguity
  // false when the alternative's refinement slid into the best's minimum and its closed-form
  // (IPPE) solution is given instead (planar_pose.h).
  bool alternative_refined = false;
  double ambiguity_ratio = 1;  // best / alternative RMS, in [0, 1]; near 1: indistinguishable
  bool ambiguous = false;      // see MarkerPoseOptions::ambiguity_min_chi2
  double corner_sigma_px = 0;  // the sigma the covariance and the test used
  PoseCovariance covariance = PoseCovariance::Zero();  // of best, pose_covariance.h's order
  PoseSigma sigma;  // the covariance as standard deviations, mm and degrees
};

// corners_px: the printed square's corners TL, TR, BR, BL as printed, distorted pixels; side_m:
// the printed square's side in metres. Throws InvalidArgument for a side that is not positive,
// corners that are degenerate (repeated, collinear) or a pose with a corner behind the camera.
MarkerPose solve_marker_pose(const Camera& camera, const std::array<Eigen::Vector2d, 4>& corners_px,
                             double side_m, const MarkerPoseOptions& options = {});

}  // namespace waymark
