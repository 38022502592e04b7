#pragma once
// Every module's public headers in one include, for programs that would rather not pick:
// `#include <waymark/waymark.h>` and link waymark::waymark. Each module's headers can also be
// included alone (and its target, e.g. waymark::detect, linked alone) to build and link less.
// Left out: core/simd_clones.h, the library's own compiler macros for its hot loops.

#include <waymark/core/bilinear.h>
#include <waymark/core/camera.h>
#include <waymark/core/error.h>
#include <waymark/core/homography.h>
#include <waymark/core/image_view.h>
#include <waymark/core/plane_geometry.h>
#include <waymark/core/rigid3.h>
#include <waymark/core/statistics.h>
#include <waymark/core/target_print.h>
#include <waymark/core/units.h>

#include <waymark/io/atomic_file.h>
#include <waymark/io/camera_file.h>
#include <waymark/io/frame_source.h>
#include <waymark/io/overlay.h>
#include <waymark/io/result_writer.h>
#include <waymark/io/yaml_fields.h>

#include <waymark/markers/code_lookup.h>
#include <waymark/markers/family.h>
#include <waymark/markers/foreign_codes.h>
#include <waymark/markers/marker_geometry.h>
#include <waymark/markers/marker_print.h>
#include <waymark/markers/marker_spec.h>

#include <waymark/detect/marker_detector.h>

#include <waymark/boards/board_detector.h>
#include <waymark/boards/charuco_print.h>
#include <waymark/boards/checkerboard.h>
#include <waymark/boards/checkerboard_centre.h>
#include <waymark/boards/checkerboard_detector.h>
#include <waymark/boards/marker_board.h>
#include <waymark/boards/target_spec.h>

#include <waymark/print/charuco_sheet.h>
#include <waymark/print/checkerboard_sheet.h>
#include <waymark/print/marker_sheet.h>
#include <waymark/print/vector_page.h>

#include <waymark/sim/charuco_calibration_views.h>
#include <waymark/sim/charuco_views.h>
#include <waymark/sim/checkerboard_views.h>
#include <waymark/sim/ground_truth_json.h>
#include <waymark/sim/marker_object_views.h>
#include <waymark/sim/marker_views.h>
#include <waymark/sim/renderer.h>
#include <waymark/sim/scene.h>
#include <waymark/sim/scene_file.h>
#include <waymark/sim/target_print_from_spec.h>

#include <waymark/pose/board_pose.h>
#include <waymark/pose/marker_pose.h>
#include <waymark/pose/planar_pose.h>
#include <waymark/pose/pose_covariance.h>

#include <waymark/calib/advice.h>
#include <waymark/calib/calibrate_images.h>
#include <waymark/calib/calibration.h>
#include <waymark/calib/calibration_error.h>
#include <waymark/calib/calibration_files.h>
#include <waymark/calib/calibration_report.h>
#include <waymark/calib/calibration_target.h>
#include <waymark/calib/calibration_view.h>
#include <waymark/calib/camera_fit.h>
#include <waymark/calib/check_calibration.h>
#include <waymark/calib/check_report.h>
#include <waymark/calib/coverage.h>
#include <waymark/calib/distortion_model.h>
#include <waymark/calib/outlier_rejection.h>
#include <waymark/calib/sharpness.h>
#include <waymark/calib/view_detection.h>

#include <waymark/maps/map_builder.h>
#include <waymark/maps/map_pose.h>
#include <waymark/maps/marker_map.h>
#include <waymark/maps/marker_map_file.h>

#include <waymark/localize/motion_imm.h>
#include <waymark/localize/pose_filter.h>
#include <waymark/localize/pose_noise.h>
