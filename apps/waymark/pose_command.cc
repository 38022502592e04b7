// waymark pose --camera FILE --target checkerboard:COLSxROWS:SQUARE | marker:FAMILY:SIDE |
//   charuco:... | grid:... | BOARD.yaml | MAP.yaml INPUT...
// Detects the target and solves its pose in the camera frame in every frame: camera_from_board
// (--smooth filters a checkerboard's), or camera_from_marker for every marker of the family, with
// both solutions of the planar ambiguity and the pose's standard deviations, or camera_from_map
// from every visible marker of a marker map (map_run.h).

#include <iostream>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <waymark/boards/target_spec.h>
#include <waymark/core/error.h>
#include <waymark/io/camera_file.h>
#include <waymark/io/frame_source.h>
#include <waymark/markers/marker_spec.h>
#include <waymark/sim/board_file.h>

#include "board_run.h"
#include "checkerboard_run.h"
#include "commands.h"
#include "common_options.h"
#include "map_run.h"
#include "marker_run.h"

namespace waymark::cli {
namespace {

constexpr std::string_view kMarkerPrefix = "marker:";

struct PoseArgs {
  std::string camera_file;
  std::string target;
  std::vector<std::string> inputs;
  bool csv = false;
  bool smooth = false;
  bool full_precision = false;
  std::string annotate_dir;
  double corner_sigma_px = MarkerPoseOptions{}.corner_sigma_px;
};

void run_marker_poses(const PoseArgs& args) {
  if (args.smooth) {
    throw InvalidArgument("--smooth filters a checkerboard's pose; it does not take markers yet");
  }
  MarkerPoseTarget target{parse_marker_family_spec(args.target), load_camera(args.camera_file), {}};
  target.options.corner_sigma_px = args.corner_sigma_px;
  MarkerRunOptions options;
  options.detector.families = {std::string(target.markers.family->name())};
  options.pose = std::move(target);
  options.csv = args.csv;
  options.full_precision = args.full_precision;
  if (!args.annotate_dir.empty()) options.annotate_dir = args.annotate_dir;
  const std::unique_ptr<FrameSource> source = open_frame_source(args.inputs, {});
  run_markers(*source, options, std::cout);
}

void run_map_target(const PoseArgs& args) {
  if (args.smooth) throw InvalidArgument("--smooth filters a checkerboard's pose; not a map's yet");
  const MarkerMap map = load_map_target(args.target);
  MapRunOptions options;
  options.camera = load_camera(args.camera_file);
  options.pose.marker.corner_sigma_px = args.corner_sigma_px;
  options.csv = args.csv;
  options.full_precision = args.full_precision;
  if (!args.annotate_dir.empty()) options.annotate_dir = args.annotate_dir;
  const std::unique_ptr<FrameSource> source = open_frame_source(args.inputs, {});
  run_map_pose(*source, map, options, std::cout);
}

void run_marker_board_pose(const PoseArgs& args) {
  if (args.smooth || args.csv) {
    throw InvalidArgument(
        "--smooth and --csv are for checkerboards and markers; a board of "
        "markers (charuco:, grid:) gives JSON lines");
  }
  BoardRunOptions options{args.target,
                          load_board_target(args.target),
                          load_camera(args.camera_file),
                          args.full_precision,
                          {}};
  if (!args.annotate_dir.empty()) options.annotate_dir = args.annotate_dir;
  const std::unique_ptr<FrameSource> source = open_frame_source(args.inputs, {});
  run_board(*source, options, std::cout);
}

void run_board_pose(const PoseArgs& args) {
  const Checkerboard board = parse_checkerboard_spec(args.target);
  CheckerboardRunOptions options;
  options.target_spec = args.target;
  options.camera = load_camera(args.camera_file);
  options.csv = args.csv;
  options.smooth = args.smooth;
  options.full_precision = args.full_precision;
  if (!args.annotate_dir.empty()) options.annotate_dir = args.annotate_dir;
  const std::unique_ptr<FrameSource> source = open_frame_source(args.inputs, {});
  run_checkerboard(*source, board, options, std::cout);
}

}  // namespace

void add_pose_command(CLI::App& app) {
  auto args = std::make_shared<PoseArgs>();
  CLI::App* cmd = app.add_subcommand(
      "pose", "Detect a target and give its 6-DOF pose in the camera frame, per frame");
  add_camera_option(*cmd, args->camera_file);
  cmd->add_option("--target", args->target,
                  "checkerboard:COLSxROWS:SQUARE (COLSxROWS inner corners, e.g. "
                  "checkerboard:9x6:25mm) or marker:FAMILY:SIDE, every marker of the family "
                  "printed SIDE wide (e.g. marker:apriltag_36h11:80mm), a board of markers: "
                  "charuco:COLSxROWS:SQUARE:MARKER:FAMILY (COLSxROWS squares, e.g. "
                  "charuco:5x7:40mm:20mm:aruco_6x6_250) or grid:COLSxROWS:MARKER:GAP:FAMILY "
                  "(COLSxROWS markers, e.g. grid:5x7:40mm:10mm:aruco_6x6_250) or its board file "
                  "BOARD.yaml (examples/boards/README.md), or a marker map file MAP.yaml (.yaml "
                  "or .yml; examples/maps/README.md): the camera's pose in the map")
      ->required();
  add_inputs_option(*cmd, args->inputs);
  cmd->add_flag("--csv", args->csv, "write CSV instead of JSON lines");
  add_full_precision_flag(*cmd, args->full_precision);
  cmd->add_flag("--smooth", args->smooth,
                "checkerboards: filter the pose over time (removes jitter, follows motion; "
                "resets when lost)");
  const CLI::Option* corner_sigma =
      cmd->add_option(
             "--corner-sigma", args->corner_sigma_px,
             "markers and maps: corner noise in pixels per coordinate that sigma_mm, sigma_deg and "
             "ambiguous assume, when the fit's residual is not larger (e.g. 0.3 for "
             "blurred or compressed video)")
          ->check(CLI::PositiveNumber)
          ->capture_default_str();
  cmd->add_option("--annotate", args->annotate_dir,
                  "write each frame with corners and the pose drawn into this folder (a board's "
                  "axes and centre; each marker's axes and a cube on its face; a map's points "
                  "with their names), named after its source: left01.jpg -> left01.png, a video's "
                  "frame 17 -> <video>_0017.png");
  cmd->callback([args, corner_sigma] {
    if (std::string_view(args->target).starts_with(kMarkerPrefix)) {
      run_marker_poses(*args);
      return;
    }
    const bool board_file = is_yaml_target(args->target) && is_board_file(args->target);
    if (is_yaml_target(args->target) && !board_file) {
      run_map_target(*args);
      return;
    }
    if (corner_sigma->count() > 0) {
      throw InvalidArgument("--corner-sigma is for marker targets (marker:FAMILY:SIDE, MAP.yaml)");
    }
    if (board_file || is_board_spec(args->target)) {
      run_marker_board_pose(*args);
      return;
    }
    run_board_pose(*args);
  });
  cmd->footer(
      std::string("A marker's pose comes with the other solution of the planar ambiguity\n"
                  "(\"alternative\") and \"ambiguous\" when the image cannot tell the two apart\n"
                  "(small, far or nearly frontal markers): then use it only with other evidence.\n"
                  "sigma_mm and sigma_deg assume corners good to --corner-sigma or to the fit's\n"
                  "residual, whichever is larger.\n"
                  "A map's pose comes from every map marker in view; markers whose corners do\n"
                  "not fit it (moved, misplaced) are listed in \"markers_rejected\".\n") +
      kMarkerSizeHelp + "\n" + kLengthHelp + "\n" + kExitCodesHelp + "\n");
}

}  // namespace waymark::cli
