// waymark pose --camera FILE --target checkerboard:COLSxROWS:SQUARE INPUT...
// Detects the target and solves camera_from_board in every frame; --smooth filters the pose.

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <waymark/boards/target_spec.h>
#include <waymark/io/camera_file.h>
#include <waymark/io/frame_source.h>

#include "checkerboard_run.h"
#include "commands.h"
#include "common_options.h"

namespace waymark::cli {

void add_pose_command(CLI::App& app) {
  struct Args {
    std::string camera_file;
    std::string target;
    std::vector<std::string> inputs;
    bool csv = false;
    bool smooth = false;
    bool full_precision = false;
    std::string annotate_dir;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "pose", "Detect a target and give its 6-DOF pose in the camera frame, per frame");
  add_camera_option(*cmd, args->camera_file);
  add_checkerboard_target_option(*cmd, args->target);
  add_inputs_option(*cmd, args->inputs);
  cmd->add_flag("--csv", args->csv, "write CSV instead of JSON lines");
  add_full_precision_flag(*cmd, args->full_precision);
  cmd->add_flag("--smooth", args->smooth,
                "filter the pose over time (removes jitter, follows motion; resets when lost)");
  cmd->add_option("--annotate", args->annotate_dir,
                  "write each frame with corners, board axes and centre drawn into this folder, "
                  "named after its source: left01.jpg -> left01.png, a video's frame 17 -> "
                  "<video>_0017.png");
  cmd->callback([args] {
    const Checkerboard board = parse_checkerboard_spec(args->target);
    CheckerboardRunOptions options;
    options.target_spec = args->target;
    options.camera = load_camera(args->camera_file);
    options.csv = args->csv;
    options.smooth = args->smooth;
    options.full_precision = args->full_precision;
    if (!args->annotate_dir.empty()) options.annotate_dir = args->annotate_dir;
    const std::unique_ptr<FrameSource> source = open_frame_source(args->inputs, {});
    run_checkerboard(*source, board, options, std::cout);
  });
  cmd->footer(std::string(kLengthHelp) + "\n" + kExitCodesHelp + "\n");
}

}  // namespace waymark::cli
