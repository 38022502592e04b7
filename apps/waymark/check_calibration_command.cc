// waymark check-calibration --camera camera.yml --target checkerboard:... | charuco:... INPUT...
// Measures a calibration's reprojection error on views it was not fitted to: per view (board
// pose solved with the intrinsics fixed) and overall. JSON on stdout, a report on stderr.

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <waymark/calib/calibration_target.h>
#include <waymark/calib/check_calibration.h>
#include <waymark/calib/check_report.h>
#include <waymark/io/camera_file.h>
#include <waymark/io/frame_source.h>

#include "commands.h"
#include "common_options.h"

namespace waymark::cli {

void add_check_calibration_command(CLI::App& app) {
  struct Args {
    std::string camera_file;
    std::string target;
    std::vector<std::string> inputs;
    int every = 1;
    int views = 0;
    bool full_precision = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("check-calibration",
                                     "Report a calibration's reprojection error on new images of a "
                                     "checkerboard or a ChArUco board");
  add_camera_option(*cmd, args->camera_file);
  add_calibration_target_option(*cmd, args->target);
  add_inputs_option(*cmd, args->inputs);
  add_every_option(*cmd, args->every);
  add_views_option(*cmd, args->views);
  add_full_precision_flag(*cmd, args->full_precision);
  cmd->callback([args] {
    const CalibrationTarget target = parse_calibration_target(args->target);
    require_views_for_cameras(args->inputs, args->views);
    const Camera camera = load_camera(args->camera_file);
    FrameSourceOptions source_options;
    source_options.every = args->every;
    const std::unique_ptr<FrameSource> source = open_frame_source(args->inputs, source_options);
    ProgressLine progress;
    const CalibrationCheck check = check_calibration_images(
        *source, camera, target, {}, [&](const DetectionProgress& p) { progress.show(p); },
        args->views);
    progress.end();
    write_calibration_check_report(std::cerr, check);
    std::cout << as_written(calibration_check_json(check), args->full_precision).dump(2) << "\n";
    if (!check.unreadable_frames.empty()) {
      throw UnreadableFrames(static_cast<int>(check.unreadable_frames.size()));
    }
  });
  cmd->footer(std::string(kLengthHelp) + "\n" + kExitCodesHelp + "\n");
}

}  // namespace waymark::cli
