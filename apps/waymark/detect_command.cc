// waymark detect --target checkerboard:COLSxROWS:SQUARE INPUT...
// Finds the target in every frame and prints one record per frame (no camera needed).

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <waymark/boards/target_spec.h>
#include <waymark/io/frame_source.h>

#include "checkerboard_run.h"
#include "commands.h"
#include "common_options.h"

namespace waymark::cli {

void add_detect_command(CLI::App& app) {
  struct Args {
    std::string target;
    std::vector<std::string> inputs;
    bool csv = false;
    std::string annotate_dir;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "detect", "Detect a target in images, a folder, a video or a camera; one record per frame");
  add_checkerboard_target_option(*cmd, args->target);
  add_inputs_option(*cmd, args->inputs, /*live=*/true);
  cmd->add_flag("--csv", args->csv, "write CSV instead of JSON lines");
  cmd->add_option("--annotate", args->annotate_dir,
                  "write each frame with numbered corners and the centre drawn into this folder");
  cmd->callback([args] {
    const Checkerboard board = parse_checkerboard_spec(args->target);
    CheckerboardRunOptions options;
    options.target_spec = args->target;
    options.csv = args->csv;
    if (!args->annotate_dir.empty()) options.annotate_dir = args->annotate_dir;
    const std::unique_ptr<FrameSource> source = open_frame_source(args->inputs, {});
    run_checkerboard(*source, board, options, std::cout);
  });
}

}  // namespace waymark::cli
