// waymark check-calibration --camera camera.yml --target checkerboard:COLSxROWS:SQUARE INPUT...
// Measures a calibration's reprojection error on views it was not fitted to: per view (board
// pose solved with the intrinsics fixed) and overall. JSON on stdout, a report on stderr.

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <waymark/boards/target_spec.h>
#include <waymark/calib/check_calibration.h>
#include <waymark/calib/check_report.h>
#include <waymark/io/camera_file.h>
#include <waymark/io/frame_source.h>

#include "commands.h"

namespace waymark::cli {

void add_check_calibration_command(CLI::App& app) {
  struct Args {
    std::string camera_file;
    std::string target;
    std::vector<std::string> inputs;
    int every = 1;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "check-calibration",
      "Report a calibration's reprojection error on new images of a checkerboard");
  cmd->add_option("--camera", args->camera_file,
                  "camera intrinsics: OpenCV calibration YAML or ROS camera_info YAML")
      ->required();
  cmd->add_option("--target", args->target,
                  "checkerboard:COLSxROWS:SQUARE, COLSxROWS inner corners, e.g. "
                  "checkerboard:9x6:25mm")
      ->required();
  cmd->add_option("inputs", args->inputs, "image files, folders of images or video files")
      ->required();
  cmd->add_option("--every", args->every, "use every N-th frame (thins out a video; default 1)");
  cmd->callback([args] {
    const Checkerboard board = parse_checkerboard_spec(args->target);
    const Camera camera = load_camera(args->camera_file);
    FrameSourceOptions source_options;
    source_options.every = args->every;
    const std::unique_ptr<FrameSource> source = open_frame_source(args->inputs, source_options);
    // One status line on stderr, rewritten in place; ended before anything else is printed.
    bool progress_shown = false;
    const auto show_progress = [&](const DetectionProgress& progress) {
      std::cerr << "\rdetecting: " << progress.frames_read << " frames, " << progress.views_found
                << " with the board" << std::flush;
      progress_shown = true;
    };
    const CalibrationCheck check = [&] {
      try {
        return check_calibration_images(*source, camera, board, {}, show_progress);
      } catch (...) {
        if (progress_shown) std::cerr << "\n";  // the error message gets a line of its own
        throw;
      }
    }();
    if (progress_shown) std::cerr << "\n";
    write_calibration_check_report(std::cerr, check);
    std::cout << calibration_check_json(check).dump(2) << "\n";
  });
}

}  // namespace waymark::cli
