#include "marker_run.h"

#include <chrono>
#include <ostream>
#include <string>

#include <opencv2/imgproc.hpp>

#include <waymark/core/image_view.h>
#include <waymark/io/overlay.h>
#include <waymark/io/result_writer.h>

#include "annotation.h"
#include "common_options.h"
#include "marker_record.h"

namespace waymark::cli {
namespace {

// Numbered corners (0 = top-left as printed) and the family and id at the marker's centre.
void write_annotation(AnnotationFolder& folder, const Frame& frame,
                      const MarkerFrameReport& report) {
  cv::Mat canvas = annotation_canvas(frame);
  for (const MarkerDetection& m : report.markers) {
    draw_numbered_points(canvas, {m.corners_px.begin(), m.corners_px.end()});
    const Eigen::Vector2d centre =
        0.25 * (m.corners_px[0] + m.corners_px[1] + m.corners_px[2] + m.corners_px[3]);
    std::string label(m.family->name());
    label += " ";
    label += std::to_string(m.id);
    draw_cross(canvas, centre, cv::Scalar(0, 255, 255), 6, label);
  }
  folder.write(frame, canvas);
}

void write_record(const MarkerFrameReport& report, bool full_precision, JsonLinesWriter& json,
                  std::optional<CsvWriter>& csv) {
  if (csv) {
    for (const auto& row : marker_csv_rows(report)) csv->write_row(row);
  } else {
    json.write(as_written(to_json(report), full_precision));
  }
}

}  // namespace

void run_markers(FrameSource& source, const MarkerRunOptions& options, std::ostream& out) {
  const MarkerDetector detector(options.detector);
  std::optional<AnnotationFolder> annotations;
  if (options.annotate_dir) annotations.emplace(*options.annotate_dir);
  JsonLinesWriter json(out);
  std::optional<CsvWriter> csv;
  if (options.csv) csv.emplace(out, marker_csv_header());

  int unreadable = 0;
  while (std::optional<Frame> frame = source.next()) {
    MarkerFrameReport report;
    report.frame = frame->index;
    report.source = frame->source;
    report.time_s = frame->time_s;
    report.error = frame->error;
    if (!frame->error.empty()) {
      ++unreadable;
      write_record(report, options.full_precision, json, csv);
      continue;
    }
    const auto start = std::chrono::steady_clock::now();
    report.markers = detector.detect(view_of(frame->gray));
    report.detect_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    write_record(report, options.full_precision, json, csv);
    if (annotations) write_annotation(*annotations, *frame, report);
  }
  if (unreadable > 0) throw UnreadableFrames(unreadable);
}

}  // namespace waymark::cli
