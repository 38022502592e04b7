#pragma once
// The camera's pose in a marker map (maps/marker_map.h) from the map markers one image shows:
// camera_from_map, solved jointly from every map marker's corners, with the markers that do not
// fit (moved since the map was made, or placed wrongly in it) found and left out.
//
// How (solve_map_pose):
//  1. Hypotheses: each seen map marker's own pose, both solutions of its planar ambiguity
//     (pose/marker_pose.h), each giving camera_from_map = camera_from_marker * marker_from_map.
//  2. Each hypothesis is checked against every seen marker: a marker agrees when its corners,
//     projected through the camera's distortion model, lie within `candidate_rms_px` of the
//     detected ones. The hypothesis is refined (Levenberg-Marquardt on the reprojection error of
//     the agreeing markers' corners, cv::solvePnPRefineLM), the markers are checked again with
//     the tighter `inlier_rms_px`, and it is refined once more on those inliers.
//  3. The hypothesis with the most inliers wins, then the lower corner error. Once one has every
//     seen marker as an inlier the rest are skipped: they could only reach the same minimum.
// A single marker's wrong solution of the planar ambiguity puts the other markers' corners off
// by more than the threshold, or its refinement on them slides into the right minimum: the
// ambiguity is resolved by the others. A moved marker fits no hypothesis the others agree on, so
// it is rejected, not averaged in; it could win only where it outnumbers the markers that agree.
//
// Measured on rendered views of examples/maps/a4_six_markers.yaml (six 50 mm markers on an A4
// sheet, 640x480, f = 560 px; map_pose_test.cc): at 0.42 m, tilted up to 30 degrees, errors
// below 0.08 mm and 0.03 degree; far (1.1-1.7 m) and nearly frontal, where 16 of 360 single
// markers' best poses were the flipped ones, the joint pose flipped in none of 60 views (worst
// rotation error 0.16 degree); one marker slid 11 mm on the sheet was rejected at 13-16 px in
// each of 6 views, the pose still within 0.09 mm and 0.03 degree.
//
// Covariance (pose/pose_covariance.h) of camera_from_map in that header's parameterisation: a
// small rotation about the map origin with the camera's axes, then a translation of the map
// origin in the camera frame; from the inliers' corners and a corner sigma chosen as a single
// marker's is (MarkerPoseOptions: the larger of corner_sigma_px and the fit's own residual).

#include <cstddef>
#include <optional>
#include <vector>

#include <waymark/core/camera.h>
#include <waymark/core/rigid3.h>
#include <waymark/detect/marker_detector.h>
#include <waymark/maps/marker_map.h>
#include <waymark/pose/marker_pose.h>
#include <waymark/pose/pose_covariance.h>

namespace waymark {

struct MapPoseOptions {
  // A marker agrees with a hypothesis from another marker's single pose when the RMS distance of
  // its projected corners from the detected ones is below this, pixels. Loose, because a single
  // marker's pose is uncertain: its rotation error, a degree or two for a small marker, moves
  // markers 0.15 m away by several pixels; the refinement on the agreeing markers removes it.
  // Raise it when single markers are much less sure of their pose than that (tiny, blurred),
  // lower it when many markers sit close together and one may be moved by little. > 0,
  // default 10.
  double candidate_rms_px = 10;
  // A marker is used (an inlier) when the RMS distance of its corners under the refined joint
  // pose is below this, pixels; else it is rejected. The detector's corners are good to about
  // 0.1 px, and a map measured to a millimetre puts corners within about 1.5 px of their place
  // at 0.4 m (f = 600 px); a marker moved by 5 mm there is 7 px off. Raise it for a map measured
  // by tape, lower it to catch smaller moves. In (0, candidate_rms_px], default 2.
  double inlier_rms_px = 2;
  // The single markers' poses (the hypotheses) and the corner noise of the covariance.
  MarkerPoseOptions marker;

  // Throws InvalidArgument naming the bad field.
  void validate() const;
};

// One seen map marker and how it fits the joint pose. `marker` points into the map given to
// solve_map_pose, which must outlive the result.
struct MapMarkerFit {
  std::size_t detection = 0;       // index into the detections given to solve_map_pose
  const MapMarker* marker = {};    // the map's marker of that family and id
  double reprojection_rms_px = 0;  // its corners under camera_from_map, RMS distance, pixels
};

struct MapPose {
  Rigid3 camera_from_map;
  std::vector<MapMarkerFit> used;      // the inliers the pose was fitted to, never empty
  std::vector<MapMarkerFit> rejected;  // seen map markers whose corners stay off
  double reprojection_rms_px = 0;      // over the used markers' corners
  // True when the pose rests on a single marker whose own pose is ambiguous (marker_pose.h):
  // no other marker resolved the planar ambiguity.
  bool ambiguous = false;
  double corner_sigma_px = 0;  // the sigma the covariance used
  PoseCovariance covariance = PoseCovariance::Zero();
  PoseSigma sigma;  // the covariance as standard deviations, mm and degrees
};

// detections: any detector output; those whose (family, id) the map lacks are ignored. Returns
// nullopt when no detection is of a map marker, or none of their corners give a
// pose (nothing seen is a result, not an error). Throws
// InvalidArgument for options that fail validate().
std::optional<MapPose> solve_map_pose(const Camera& camera, const MarkerMap& map,
                                      const std::vector<MarkerDetection>& detections,
                                      const MapPoseOptions& options = {});

}  // namespace waymark
