#include "checkerboard_run.h"

#include <chrono>
#include <limits>
#include <ostream>

#include <waymark/boards/checkerboard_centre.h>
#include <waymark/boards/checkerboard_detector.h>
#include <waymark/calib/view_detection.h>
#include <waymark/core/error.h>
#include <waymark/core/image_view.h>
#include <waymark/io/overlay.h>
#include <waymark/io/result_writer.h>
#include <waymark/localize/pose_filter.h>
#include <waymark/pose/planar_pose.h>

#include "annotation.h"
#include "checkerboard_record.h"
#include "common_options.h"

namespace waymark::cli {
namespace {

void write_annotation(AnnotationFolder& folder, const Frame& frame,
                      const CheckerboardFrameReport& report, const std::optional<Camera>& camera,
                      double axis_length_m) {
  cv::Mat canvas = annotation_canvas(frame);
  if (report.detection) {
    draw_numbered_points(canvas, report.detection->corners_px);
    if (report.pose && camera) {
      draw_axes(canvas, *camera, report.pose->camera_from_board, axis_length_m);
    }
    if (report.centre_px)
      draw_cross(canvas, *report.centre_px, cv::Scalar(0, 255, 255), 12, "centre");
  }
  folder.write(frame, canvas);
}

}  // namespace

void run_checkerboard(FrameSource& source, const Checkerboard& board,
                      const CheckerboardRunOptions& options, std::ostream& out,
                      const std::function<void(const CheckerboardFrameOutcome&)>& on_frame) {
  if (options.smooth && !options.camera) {
    throw InvalidArgument("--smooth filters the pose and needs a camera (waymark pose)");
  }
  std::optional<AnnotationFolder> annotations;
  if (options.annotate_dir) annotations.emplace(*options.annotate_dir);
  const CheckerboardDetector detector(board.grid());
  const std::vector<Eigen::Vector3d> corners_in_board = board.corners_in_board();
  const int corner_count = board.grid().corner_count();
  const bool with_pose = options.camera.has_value();
  PoseFilter filter;
  JsonLinesWriter json(out);
  std::optional<CsvWriter> csv;
  if (options.csv) csv.emplace(out, csv_header(corner_count, with_pose));

  const auto write_record = [&](const CheckerboardFrameReport& report) {
    if (csv) {
      csv->write_row(csv_row(report, corner_count, with_pose));
    } else {
      json.write(as_written(to_json(report), options.full_precision));
    }
  };
  int unreadable = 0;
  while (std::optional<Frame> frame = source.next()) {
    CheckerboardFrameReport report;
    report.frame = frame->index;
    report.source = frame->source;
    report.time_s = frame->time_s;
    report.target = options.target_spec;
    if (!frame->error.empty()) {
      ++unreadable;
      report.error = frame->error;
      filter.reset();  // a gap in the frames, as a frame without the board is
      write_record(report);
      continue;
    }
    if (options.camera) check_frame_size(*options.camera, *frame);

    const auto start = std::chrono::steady_clock::now();
    report.detection = detector.detect(view_of(frame->gray));
    report.detect_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

    CheckerboardFrameOutcome outcome;
    outcome.frame_index = frame->index;
    outcome.time_s = frame->time_s;
    outcome.detected = report.detection.has_value();
    if (report.detection) {
      const auto& corners_px = report.detection->corners_px;
      report.centre_px = options.camera
                             ? checkerboard_centre_px(board.grid(), corners_px, *options.camera)
                             : checkerboard_centre_px(board.grid(), corners_px);
      if (options.camera) {
        const PlanarPose pose = solve_planar_pose(*options.camera, corners_in_board, corners_px);
        BoardPoseReport pose_report;
        pose_report.camera_from_board = pose.camera_from_target;
        pose_report.reprojection_rms_px = pose.reprojection_rms_px;
        if (options.smooth) {
          pose_report.camera_from_board = filter.update(pose.camera_from_target, frame->time_s);
          pose_report.smoothed = true;
        }
        // The origin is at the board's centre, in front of the camera whenever it is seen.
        pose_report.centre_projected_px =
            options.camera->project(pose_report.camera_from_board.translation_m())
                .value_or(Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN()));
        outcome.camera_from_board = pose_report.camera_from_board;
        outcome.measured_camera_from_board = pose.camera_from_target;
        report.pose = pose_report;
      }
    } else {
      filter.reset();  // never carry a smoothed pose across a frame without the board
    }

    write_record(report);
    if (annotations)
      write_annotation(*annotations, *frame, report, options.camera, 2 * board.square_m());
    if (on_frame) on_frame(outcome);
  }
  if (unreadable > 0) throw UnreadableFrames(unreadable);
}

}  // namespace waymark::cli
