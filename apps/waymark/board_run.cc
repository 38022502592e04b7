#include "board_run.h"

#include <chrono>
#include <ostream>
#include <string>
#include <type_traits>
#include <vector>

#include <nlohmann/json.hpp>

#include <waymark/boards/board_detector.h>
#include <waymark/calib/view_detection.h>
#include <waymark/core/image_view.h>
#include <waymark/io/overlay.h>
#include <waymark/io/result_writer.h>
#include <waymark/pose/board_pose.h>

#include "annotation.h"
#include "common_options.h"
#include "json_arrays.h"

namespace waymark::cli {
namespace {

// The board's entry of a frame's record: its points and, when solved, camera_from_board with
// the other solution of the planar ambiguity and the markers used and rejected.
nlohmann::json board_json(const std::string& target, const BoardDetection& detection,
                          const std::optional<BoardPose>& pose) {
  nlohmann::json corners = nlohmann::json::array();
  for (const BoardPoint& p : detection.points) {
    corners.push_back({{"id", p.id}, {"px", to_array(p.px)}});
  }
  nlohmann::json markers = nlohmann::json::array();
  for (const BoardMarker& m : detection.markers) markers.push_back(m.detection.id);
  nlohmann::json board = {{"target", target},
                          {"corners", std::move(corners)},
                          {"markers_found", std::move(markers)},
                          {"solved", pose.has_value()}};
  if (!pose) return board;
  const Rigid3& t = pose->pose.camera_from_target;
  const Rigid3& other = pose->pose.alternative_camera_from_target;
  board["camera_from_board"] = {{"rvec", to_array(t.rvec())},
                                {"tvec_m", to_array(t.translation_m())},
                                {"quaternion_wxyz", to_array(t.quaternion_wxyz())},
                                {"distance_m", t.translation_m().norm()},
                                {"reprojection_rms_px", pose->pose.reprojection_rms_px}};
  board["alternative"] = {{"rvec", to_array(other.rvec())},
                          {"tvec_m", to_array(other.translation_m())},
                          {"reprojection_rms_px", pose->pose.alternative_reprojection_rms_px},
                          {"refined", pose->pose.alternative_refined}};
  board["ambiguity_ratio"] = pose->pose.ambiguity_ratio();
  board["corners_used"] = pose->points_used;
  board["markers_used"] = pose->used_marker_ids;
  board["markers_rejected"] = pose->rejected_marker_ids;
  return board;
}

// The board's points (a ChArUco corner labelled with its id) and, when solved, its axes, each
// two squares or two marker pitches long.
void write_annotation(AnnotationFolder& folder, const Frame& frame, const BoardDetection& detection,
                      const std::optional<BoardPose>& pose, const BoardRunOptions& options) {
  cv::Mat canvas = annotation_canvas(frame);
  const bool charuco = std::holds_alternative<CharucoBoardSpec>(options.board);
  for (const BoardPoint& p : detection.points) {
    draw_cross(canvas, p.px, cv::Scalar(0, 255, 255), 6, charuco ? std::to_string(p.id) : "");
  }
  if (pose) {
    const double axis_m = std::visit(
        [](const auto& spec) {
          if constexpr (std::is_same_v<std::decay_t<decltype(spec)>, CharucoBoardSpec>) {
            return 2 * spec.square_m;
          } else {
            return 2 * (spec.marker_m + spec.gap_m);
          }
        },
        options.board);
    draw_axes(canvas, options.camera, pose->pose.camera_from_target, axis_m);
  }
  folder.write(frame, canvas);
}

}  // namespace

void run_board(FrameSource& source, const BoardRunOptions& options, std::ostream& out) {
  const BoardDetector detector(options.board);
  std::optional<AnnotationFolder> annotations;
  if (options.annotate_dir) annotations.emplace(*options.annotate_dir);
  JsonLinesWriter json(out);
  int unreadable = 0;
  while (std::optional<Frame> frame = source.next()) {
    nlohmann::json record = {
        {"frame", frame->index}, {"source", frame->source}, {"time_s", frame->time_s}};
    if (!frame->error.empty()) {
      ++unreadable;
      record["detected"] = false;
      record["boards"] = nlohmann::json::array();
      record["error"] = frame->error;
      json.write(as_written(record, options.full_precision));
      continue;
    }
    check_frame_size(options.camera, *frame);
    const auto start = std::chrono::steady_clock::now();
    const BoardDetection detection = detector.detect(view_of(frame->gray));
    record["detect_ms"] = ms_since(start);
    const auto solve_start = std::chrono::steady_clock::now();
    const std::optional<BoardPose> pose = solve_board_pose(options.camera, detection);
    record["solve_ms"] = ms_since(solve_start);
    record["detected"] = !detection.points.empty();
    record["boards"] = nlohmann::json::array();
    if (!detection.points.empty()) {
      record["boards"].push_back(board_json(options.target_spec, detection, pose));
    }
    json.write(as_written(record, options.full_precision));
    if (annotations) write_annotation(*annotations, *frame, detection, pose, options);
  }
  if (unreadable > 0) throw UnreadableFrames(unreadable);
}

}  // namespace waymark::cli
