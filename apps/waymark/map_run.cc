#include "map_run.h"

#include <chrono>
#include <ostream>
#include <string>

#include <waymark/calib/view_detection.h>
#include <waymark/core/image_view.h>
#include <waymark/detect/marker_detector.h>
#include <waymark/io/overlay.h>
#include <waymark/io/result_writer.h>
#include <waymark/maps/marker_map_file.h>

#include "annotation.h"
#include "common_options.h"
#include "map_record.h"

namespace waymark::cli {
namespace {

// The map's axes at its origin, 5 cm long, when the pose is known, and under it each used
// marker's axes (half a side long) and a cube on its face, as the marker target draws them, and
// each of the map's points as a cyan cross with its name; each map marker's numbered corners
// and its id, in green when used and red with "rejected" when not.
void write_annotation(AnnotationFolder& folder, const Frame& frame, const MapFrameReport& report,
                      const MarkerMap& map, const Camera& camera) {
  constexpr double kAxisLengthM = 0.05;
  cv::Mat canvas = annotation_canvas(frame);
  const auto label_fits = [&](const std::vector<MapMarkerFit>& fits, const char* suffix,
                              const cv::Scalar& colour_bgr) {
    for (const MapMarkerFit& fit : fits) {
      const MarkerDetection& m = report.markers.at(fit.detection);
      draw_numbered_points(canvas, {m.corners_px.begin(), m.corners_px.end()});
      const Eigen::Vector2d centre =
          0.25 * (m.corners_px[0] + m.corners_px[1] + m.corners_px[2] + m.corners_px[3]);
      draw_cross(canvas, centre, colour_bgr, 6, std::to_string(m.id) + suffix);
    }
  };
  if (report.pose) {
    const Rigid3& camera_from_map = report.pose->camera_from_map;
    draw_axes(canvas, camera, camera_from_map, kAxisLengthM);
    for (const MapMarkerFit& fit : report.pose->used) {
      const Rigid3 camera_from_marker = camera_from_map * fit.marker->map_from_marker;
      draw_cube(canvas, camera, camera_from_marker, fit.marker->side_m);
      draw_axes(canvas, camera, camera_from_marker, 0.5 * fit.marker->side_m);
    }
    for (std::size_t i = 0; i < report.points_px.size(); ++i) {
      const std::optional<Eigen::Vector2d>& px = report.points_px[i];
      // Only inside the image: a point near the camera's plane projects arbitrarily far.
      if (!px || px->x() < 0 || px->y() < 0 || px->x() > canvas.cols - 1 ||
          px->y() > canvas.rows - 1) {
        continue;
      }
      draw_cross(canvas, *px, cv::Scalar(255, 255, 0), 8, map.points()[i].name);
    }
    label_fits(report.pose->used, "", cv::Scalar(0, 255, 0));
    label_fits(report.pose->rejected, " rejected", cv::Scalar(0, 0, 255));
  }
  folder.write(frame, canvas);
}

// The map's points in the image under the pose (nullopt behind the camera).
std::vector<std::optional<Eigen::Vector2d>> project_points(const Camera& camera,
                                                           const MarkerMap& map,
                                                           const Rigid3& camera_from_map) {
  std::vector<std::optional<Eigen::Vector2d>> points_px;
  for (const MapPoint& point : map.points()) {
    points_px.push_back(camera.project(camera_from_map * point.in_map_m));
  }
  return points_px;
}

void write_record(const MapFrameReport& report, const MarkerMap& map, bool full_precision,
                  JsonLinesWriter& json, std::optional<CsvWriter>& csv) {
  if (csv) {
    for (const auto& row : map_csv_rows(report, map)) csv->write_row(row);
  } else {
    json.write(as_written(to_json(report, map), full_precision));
  }
}

}  // namespace

MarkerMap load_map_target(const std::filesystem::path& path) {
  try {
    return load_marker_map(path);
  } catch (const FormatError& e) {
    throw InvalidArgument(e.what());
  }
}

void run_map_pose(FrameSource& source, const MarkerMap& map, const MapRunOptions& options,
                  std::ostream& out) {
  options.pose.validate();
  MarkerDetectorOptions detector_options;
  detector_options.families = map.family_names();
  const MarkerDetector detector(detector_options);
  std::optional<AnnotationFolder> annotations;
  if (options.annotate_dir) annotations.emplace(*options.annotate_dir);
  JsonLinesWriter json(out);
  std::optional<CsvWriter> csv;
  if (options.csv) csv.emplace(out, map_csv_header());

  int unreadable = 0;
  while (std::optional<Frame> frame = source.next()) {
    MapFrameReport report;
    report.frame = frame->index;
    report.source = frame->source;
    report.time_s = frame->time_s;
    report.error = frame->error;
    if (!frame->error.empty()) {
      ++unreadable;
      write_record(report, map, options.full_precision, json, csv);
      continue;
    }
    check_frame_size(options.camera, *frame);
    const auto start = std::chrono::steady_clock::now();
    report.markers = detector.detect(view_of(frame->gray));
    report.detect_ms = ms_since(start);
    const auto solve_start = std::chrono::steady_clock::now();
    report.pose = solve_map_pose(options.camera, map, report.markers, options.pose);
    report.solve_ms = ms_since(solve_start);
    if (report.pose) {
      report.points_px = project_points(options.camera, map, report.pose->camera_from_map);
    }
    write_record(report, map, options.full_precision, json, csv);
    if (annotations) write_annotation(*annotations, *frame, report, map, options.camera);
  }
  if (unreadable > 0) throw UnreadableFrames(unreadable);
}

}  // namespace waymark::cli
