// waymark detect --target checkerboard:COLSxROWS:SQUARE INPUT...
// waymark detect --family FAMILY [--family FAMILY ...] INPUT...
// Finds the checkerboard, or every square marker of the given families, in every frame and
// prints one record per frame (no camera needed).

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <waymark/boards/target_spec.h>
#include <waymark/core/error.h>
#include <waymark/io/frame_source.h>

#include "checkerboard_run.h"
#include "commands.h"
#include "common_options.h"
#include "marker_run.h"

namespace waymark::cli {

void add_detect_command(CLI::App& app) {
  struct Args {
    std::string target;
    std::vector<std::string> families;
    int decimation = MarkerDetectorOptions{}.decimation;
    int threads = MarkerDetectorOptions{}.threads;
    std::vector<std::string> inputs;
    bool csv = false;
    bool full_precision = false;
    std::string annotate_dir;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "detect",
      "Detect a checkerboard or square markers in images, a folder, a video or a camera; one "
      "record per frame");
  CLI::Option* target = add_checkerboard_target_option(*cmd, args->target, /*required=*/false);
  CLI::Option* family = cmd->add_option(
      "--family", args->families,
      "square-marker family to look for, repeatable: all are found in one pass (e.g. "
      "apriltag_36h11, aruco_6x6_250, apriltag_41h12, artag; `waymark print --help` lists them)");
  // One family per --family, so that the inputs after it stay inputs:
  // `--family apriltag_36h11 photos/*.jpg`.
  family->allow_extra_args(false);
  cmd->footer(std::string("A marker's corners_px are the corners of its printed square.\n") +
              kMarkerSizeHelp + "\n" + kLengthHelp + "\n\n" + kExitCodesHelp + "\n");
  target->excludes(family);
  family->excludes(target);
  cmd->add_option("--decimate", args->decimation,
                  "markers: search on the image shrunk by this factor (1-8): faster, but "
                  "the smallest marker found grows with it; corners stay full-resolution")
      ->check(in_range(1, 8))
      ->capture_default_str()
      ->needs(family);
  cmd->add_option("--threads", args->threads,
                  "markers: threads for decoding, 1-256 (the same result for every count)")
      ->check(in_range(1, 256))
      ->capture_default_str()
      ->needs(family);
  add_inputs_option(*cmd, args->inputs);
  cmd->add_flag("--csv", args->csv, "write CSV instead of JSON lines");
  add_full_precision_flag(*cmd, args->full_precision);
  cmd->add_option("--annotate", args->annotate_dir,
                  "write each frame with numbered corners (and the board's centre or the "
                  "markers' ids) drawn into this folder, named after its source: left01.jpg -> "
                  "left01.png, a video's frame 17 -> <video>_0017.png");
  cmd->callback([args] {
    if (args->target.empty() && args->families.empty()) {
      throw InvalidArgument(
          "say what to detect: --target checkerboard:COLSxROWS:SQUARE or --family FAMILY");
    }
    const std::unique_ptr<FrameSource> source = open_frame_source(args->inputs, {});
    if (!args->families.empty()) {
      MarkerRunOptions options;
      options.detector.families = args->families;
      options.detector.decimation = args->decimation;
      options.detector.threads = args->threads;
      options.csv = args->csv;
      options.full_precision = args->full_precision;
      if (!args->annotate_dir.empty()) options.annotate_dir = args->annotate_dir;
      run_markers(*source, options, std::cout);
      return;
    }
    const Checkerboard board = parse_checkerboard_spec(args->target);
    CheckerboardRunOptions options;
    options.target_spec = args->target;
    options.csv = args->csv;
    options.full_precision = args->full_precision;
    if (!args->annotate_dir.empty()) options.annotate_dir = args->annotate_dir;
    run_checkerboard(*source, board, options, std::cout);
  });
}

}  // namespace waymark::cli
