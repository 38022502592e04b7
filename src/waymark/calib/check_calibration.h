#pragma once
// Tests a calibration on views it was not fitted to: with the intrinsics held fixed, each view's
// board pose is solved (pose/planar_pose.h) and the corners' reprojection error measured. A
// good calibration gives errors on new views close to its own fit's; much larger errors mean
// it overfitted its views or the camera changed (zoom, focus, a knock).

#include <string>
#include <vector>

#include <waymark/calib/calibration_target.h>
#include <waymark/calib/calibration_view.h>
#include <waymark/calib/view_detection.h>
#include <waymark/core/camera.h>
#include <waymark/core/rigid3.h>
#include <waymark/io/frame_source.h>

namespace waymark {

struct ViewCheck {
  std::string source;
  double rms_px = 0;  // RMS distance between detected and reprojected corners
  Rigid3 camera_from_board;
};

struct CalibrationCheck {
  std::vector<ViewCheck> views;                   // one per view with a board
  std::vector<std::string> frames_without_board;  // when checked from frames
  std::vector<std::string> unreadable_frames;     // why each frame that could not be read failed
  double rms_px = 0;                              // RMS over every corner of every view
  double max_view_rms_px = 0;
};

// Checks `camera` on `views` (calib/calibration_view.h). Throws InvalidArgument for an empty
// list, a view whose image and board points differ in number, or one with fewer than 4 points.
CalibrationCheck check_calibration(const Camera& camera, const std::vector<CalibrationView>& views);

// Detects the target in every frame and checks `camera` on the views found. Throws
// InvalidArgument at the first frame whose size is not the camera's (a calibration holds for one
// size), before detecting it, and what detect_views() throws. `max_views` as for detect_views().
CalibrationCheck check_calibration_images(FrameSource& source, const Camera& camera,
                                          const CalibrationTarget& target,
                                          const ViewDetectorOptions& detector_options,
                                          const DetectionProgressCallback& progress,
                                          int max_views = 0);

}  // namespace waymark
