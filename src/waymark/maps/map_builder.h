#pragma once
// A marker map from photos: where square markers are, relative to one of them (the anchor), from
// overlapping images of them taken by one calibrated camera, by bundle adjustment.
//
// How (build_marker_map):
//  1. Every detection's own pose, both solutions of its planar ambiguity (pose/marker_pose.h).
//     A marker whose id one photo shows at two places or more is two prints with the same id
//     (the detector reports every place): no single pose fits both, and averaging them would
//     place it where neither is. It is named with those photos and left out from the start.
//  2. Initialisation (maps/internal/map_initialisation.h): the anchor at the identity; then, in
//     turn, the unposed views that see the most placed markers get their camera_from_map from
//     those markers (maps/map_pose.h: joint, with outliers rejected and the ambiguity resolved
//     by the others), and the markers those views see are placed: of every candidate pose (each
//     posed view's two solutions) the one whose corners fit best across every posed view that
//     sees the marker, so a flipped single pose is not taken blindly.
//  3. Bundle adjustment (Ceres; maps/internal/map_bundle_adjustment.h): one 6-DOF pose per view
//     and per marker (the anchor held at the identity), the residuals the corners' reprojection
//     errors through the camera's distortion model, under a Huber loss.
//  4. Moved markers: a marker whose corners, after the adjustment, miss in some view by more
//     than `moved_rms_px` has observations that disagree with each other (it was moved between
//     photos, or is two prints with the same id never seen together in one photo). The worst such
//     marker is left out of the map, named with the views that disagree, and the adjustment is run
//     again; until none is left. Why the whole marker and not its worst views: which of its
//     positions is the current one no photo says, and a map that places a marker where it may no
//     longer be gives wrong poses later, while a marker missing from the map costs nothing but
//     coverage.
//  5. The report: per marker its RMS, views and the position's standard deviations from the
//     adjustment's covariance, with a caveat for every marker that is poorly constrained; per
//     view its RMS.
//
// Measured (map_builder_test.cc): 12 apriltag_36h11 markers of 120 mm on two walls at 110
// degrees, 30 rendered 1280x720 photos (f = 1100 px, mild distortion, blur 0.5 px, noise 2 grey
// levels) from 0.8-1.2 m: every marker's centre within 0.053 mm of the truth (mean 0.024 mm;
// the initialisation alone: 0.122 mm, 0.051 mm), 0.043 px RMS, position sigmas 0.06-0.16 mm.
// One marker slid 30 mm along its wall in 10 of the photos: named as moved, with the 9 of its 28
// views that saw it moved (the tenth did not see it), and left out; the other 11 within 0.054
// mm. About 0.5 s per build there. A second print of one marker's id 0.2 m above the others, in
// 12 of those photos (7 showing both): named as printed twice with those 7 and left out, the
// other 11 within 0.104 mm (before, the build failed on a duplicate map entry).

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <waymark/core/camera.h>
#include <waymark/core/rigid3.h>
#include <waymark/detect/marker_detector.h>
#include <waymark/maps/map_pose.h>
#include <waymark/maps/marker_map.h>
#include <waymark/markers/family.h>

namespace waymark {

// One photo's detections, as MarkerDetector::detect gives them.
struct MapBuildView {
  std::string name;  // names the view in the report and messages (its file name)
  std::vector<MarkerDetection> markers;
};

struct MapBuildOptions {
  // The anchor: the map frame is this marker's frame (maps/marker_map.h, markers/
  // marker_geometry.h). REQUIRED: anchor_family non-null.
  const MarkerFamily* anchor_family = nullptr;
  int anchor_id = 0;
  // The printed side of a marker, metres (the marker size, family.h). REQUIRED. The CLI gives
  // one side per family (map build --markers); a value that is not positive and finite is refused
  // when the marker is first seen.
  std::function<double(const MarkerFamily& family, int id)> side_m;
  // A marker's corners missing their place in one view by more than this after the adjustment,
  // RMS pixels, mark it as moved (step 4). The detector's corners are good to about 0.1 px on
  // sharp images, and a marker moved by 5 mm at 1 m (f = 1000 px) is 5 px off; a blurred or
  // JPEG-compressed photo set may need 2-3 px. > 0, default 1.5.
  double moved_rms_px = 1.5;
  // The Huber loss's scale on each observation's 8 residuals, pixels: up to this RMS per
  // coordinate the loss is least squares; beyond it, it grows linearly so that a moved marker
  // pulls the views it is in less before step 4 names it. > 0, default 1.
  double huber_px = 1;
  // A marker whose position's largest standard deviation (from the adjustment's covariance,
  // with the corner sigma below) exceeds this is reported as poorly constrained, millimetres.
  // > 0, default 1.
  double max_position_sigma_mm = 1;
  // The corner noise the covariance assumes, pixels per coordinate, unless the adjustment's own
  // residuals say more. > 0, default MarkerPoseOptions' (0.1).
  double corner_sigma_px = MarkerPoseOptions{}.corner_sigma_px;
  // The views' initial poses from the placed markers (step 2) and the detections' own poses.
  MapPoseOptions view_pose;

  // Throws InvalidArgument naming the bad field.
  void validate() const;
};

// Why a marker in the map may be placed worse than its RMS suggests.
enum class MarkerCaveat {
  kFewViews,       // seen in fewer than 2 views: nothing checks its pose
  kLargeSigma,     // a position standard deviation above max_position_sigma_mm
  kOnlyAmbiguous,  // every one of its detections' own poses was ambiguous (marker_pose.h)
};
const char* describe(MarkerCaveat caveat);

enum class MarkerOutcome {
  kMapped,       // in the map
  kMoved,        // left out: its observations disagree (step 4)
  kUnconnected,  // left out: no chain of views links it to the anchor
  kTwoPrints,    // left out: some view shows its id at two places (step 1)
};
const char* describe(MarkerOutcome outcome);

struct MarkerBuildReport {
  const MarkerFamily* family = nullptr;
  int id = 0;
  MarkerOutcome outcome = MarkerOutcome::kMapped;
  std::vector<std::size_t> views;  // indices of the views that saw it
  // kMapped: over its corners in every view; kMoved: as the last adjustment it was in left it.
  double reprojection_rms_px = 0;
  // kMoved: the views whose corners missed by more than moved_rms_px, with that RMS.
  std::vector<std::pair<std::size_t, double>> disagreeing_views;
  // kMapped: the standard deviations of its centre in the map frame, mm (zero for the anchor).
  Eigen::Vector3d position_sigma_mm = Eigen::Vector3d::Zero();
  std::vector<MarkerCaveat> caveats;  // kMapped only; empty when well constrained
  // kTwoPrints: the views that show its id at two places or more.
  std::vector<std::size_t> views_seen_twice;
};

struct ViewBuildReport {
  std::string name;
  bool posed = false;  // false: it sees no marker linked to the anchor and was left out
  Rigid3 camera_from_map;
  std::size_t markers_used = 0;    // its observations of markers in the map
  double reprojection_rms_px = 0;  // over those markers' corners
};

struct MarkerMapBuild {
  MarkerMap map;                           // the anchor first, then by family and id; no metadata
  std::vector<MarkerBuildReport> markers;  // every marker seen, in the map's order, then the rest
  std::vector<ViewBuildReport> views;      // in the order given
  double reprojection_rms_px = 0;          // over every corner used
  double corner_sigma_px = 0;              // what the covariance used
};

// Throws InvalidArgument for: options that fail validate(), fewer than 2 views, no markers
// detected in any view, an anchor seen in no view (the message names the markers that were
// seen), a side_m that is not positive, an anchor seen at two places in one view (two prints
// share its id), and an anchor whose own observations disagree (it moved between photos: the
// map frame would move with it; choose another anchor). Markers that cannot be linked to the
// anchor, moved markers and markers printed twice are reported, not thrown.
MarkerMapBuild build_marker_map(const Camera& camera, const std::vector<MapBuildView>& views,
                                const MapBuildOptions& options);

}  // namespace waymark
