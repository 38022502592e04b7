#include "marker_run.h"

#include <chrono>
#include <ostream>
#include <string>

#include <opencv2/imgproc.hpp>

#include <waymark/calib/view_detection.h>
#include <waymark/core/image_view.h>
#include <waymark/io/overlay.h>
#include <waymark/io/result_writer.h>

#include "annotation.h"
#include "common_options.h"
#include "marker_record.h"

namespace waymark::cli {
namespace {

// Numbered corners (0 = top-left as printed) and the family and id at the marker's centre; with
// poses, each marker's axes (half a side long) and a cube on its face.
void write_annotation(AnnotationFolder& folder, const Frame& frame, const MarkerFrameReport& report,
                      const std::optional<MarkerPoseTarget>& pose) {
  cv::Mat canvas = annotation_canvas(frame);
  for (std::size_t i = 0; i < report.markers.size(); ++i) {
    const MarkerDetection& m = report.markers[i];
    if (pose) {
      const Rigid3& camera_from_marker = report.poses[i].best.camera_from_marker;
      draw_cube(canvas, pose->camera, camera_from_marker, pose->markers.side_m);
      draw_axes(canvas, pose->camera, camera_from_marker, 0.5 * pose->markers.side_m);
    }
    draw_numbered_points(canvas, {m.corners_px.begin(), m.corners_px.end()});
    const Eigen::Vector2d centre =
        0.25 * (m.corners_px[0] + m.corners_px[1] + m.corners_px[2] + m.corners_px[3]);
    std::string label(m.family->name());
    label += " ";
    label += std::to_string(m.id);
    if (pose && report.poses[i].ambiguous) label += " ambiguous";
    draw_cross(canvas, centre, cv::Scalar(0, 255, 255), 6, label);
  }
  folder.write(frame, canvas);
}

void write_record(const MarkerFrameReport& report, const MarkerRunOptions& options,
                  JsonLinesWriter& json, std::optional<CsvWriter>& csv) {
  const bool with_pose = options.pose.has_value();
  if (csv) {
    for (const auto& row : marker_csv_rows(report, with_pose)) csv->write_row(row);
  } else {
    json.write(as_written(to_json(report, with_pose), options.full_precision));
  }
}

}  // namespace

void run_markers(FrameSource& source, const MarkerRunOptions& options, std::ostream& out) {
  const MarkerDetector detector(options.detector);
  if (options.pose) options.pose->options.validate();
  std::optional<AnnotationFolder> annotations;
  if (options.annotate_dir) annotations.emplace(*options.annotate_dir);
  JsonLinesWriter json(out);
  std::optional<CsvWriter> csv;
  if (options.csv) csv.emplace(out, marker_csv_header(options.pose.has_value()));

  int unreadable = 0;
  while (std::optional<Frame> frame = source.next()) {
    MarkerFrameReport report;
    report.frame = frame->index;
    report.source = frame->source;
    report.time_s = frame->time_s;
    report.error = frame->error;
    if (!frame->error.empty()) {
      ++unreadable;
      write_record(report, options, json, csv);
      continue;
    }
    if (options.pose) check_frame_size(options.pose->camera, *frame);
    const auto start = std::chrono::steady_clock::now();
    report.markers = detector.detect(view_of(frame->gray));
    report.detect_ms = ms_since(start);
    if (options.pose) {
      const auto solve_start = std::chrono::steady_clock::now();
      for (const MarkerDetection& m : report.markers) {
        report.poses.push_back(solve_marker_pose(options.pose->camera, m.corners_px,
                                                 options.pose->markers.side_m,
                                                 options.pose->options));
      }
      report.solve_ms = ms_since(solve_start);
    }
    write_record(report, options, json, csv);
    if (annotations) write_annotation(*annotations, *frame, report, options.pose);
  }
  if (unreadable > 0) throw UnreadableFrames(unreadable);
}

}  // namespace waymark::cli
