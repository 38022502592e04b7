#include <waymark/calib/check_calibration.h>

#include <algorithm>
#include <cmath>

#include <waymark/calib/calibration_error.h>
#include <waymark/core/error.h>
#include <waymark/pose/planar_pose.h>

namespace waymark {

CalibrationCheck check_calibration(const Camera& camera,
                                   const std::vector<CalibrationView>& views) {
  if (views.empty()) throw InvalidArgument("checking a calibration needs at least one view");
  CalibrationCheck check;
  double squared_sum = 0;
  std::size_t corner_total = 0;
  for (const CalibrationView& view : views) {
    if (view.corners_px.size() != view.corners_in_board_m.size() || view.corners_px.size() < 4) {
      throw InvalidArgument("view '" + view.source + "' has " +
                            std::to_string(view.corners_px.size()) + " corners in the image and " +
                            std::to_string(view.corners_in_board_m.size()) +
                            " on the board; a view needs 4 or more, one on the board for each");
    }
    const PlanarPose pose = solve_planar_pose(camera, view.corners_in_board_m, view.corners_px);
    check.views.push_back({view.source, pose.reprojection_rms_px, pose.camera_from_target});
    squared_sum += pose.reprojection_rms_px * pose.reprojection_rms_px * view.corners_px.size();
    corner_total += view.corners_px.size();
    check.max_view_rms_px = std::max(check.max_view_rms_px, pose.reprojection_rms_px);
  }
  check.rms_px = std::sqrt(squared_sum / corner_total);
  return check;
}

CalibrationCheck check_calibration_images(FrameSource& source, const Camera& camera,
                                          const CalibrationTarget& target,
                                          const ViewDetectorOptions& detector_options,
                                          const DetectionProgressCallback& progress,
                                          int max_views) {
  DetectedViews detected =
      detect_views(source, target, detector_options, progress, &camera, max_views);
  CalibrationCheck check = check_calibration(camera, detected.views);
  check.frames_without_board = std::move(detected.frames_without_board);
  check.unreadable_frames = std::move(detected.unreadable_frames);
  return check;
}

}  // namespace waymark
