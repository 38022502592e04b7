// waymark calibrate --target checkerboard:COLSxROWS:SQUARE | charuco:... INPUT... -o camera.yml
// Calibrates the camera's intrinsics from views of a checkerboard or a ChArUco board: JSON summary
// on stdout, a readable report and progress on stderr, the camera file (and coverage picture) on
// disk.

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <waymark/calib/calibration_files.h>
#include <waymark/calib/calibration_report.h>
#include <waymark/calib/calibration_target.h>
#include <waymark/io/frame_source.h>

#include "commands.h"
#include "common_options.h"

namespace waymark::cli {

void add_calibrate_command(CLI::App& app) {
  struct Args {
    std::string target;
    std::vector<std::string> inputs;
    std::string output;
    std::string model = "k1k2p1p2k3";
    int every = 1;
    int views = 0;
    std::string ros_file;
    std::string camera_name = "camera";
    bool keep_outliers = false;
    bool full_precision = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("calibrate",
                                     "Calibrate the camera's intrinsics from images, a video or a "
                                     "camera's view of a checkerboard or a ChArUco board");
  add_calibration_target_option(*cmd, args->target);
  add_inputs_option(*cmd, args->inputs);
  cmd->add_option("-o,--output", args->output,
                  "camera file to write (OpenCV FileStorage: .yml, .xml or .json); the coverage "
                  "picture is written beside it as <name>_coverage.png")
      ->required();
  cmd->add_option("--model", args->model,
                  "distortion model: k1k2, k1k2p1p2k3 (default) or rational (k1..k6, p1, p2)");
  add_every_option(*cmd, args->every);
  add_views_option(*cmd, args->views);
  add_full_precision_flag(*cmd, args->full_precision);
  cmd->add_option("--ros", args->ros_file, "also write a ROS camera_info YAML file");
  cmd->add_option("--camera-name", args->camera_name, "camera_name in the ROS file");
  cmd->add_flag("--keep-outliers", args->keep_outliers,
                "keep every view instead of dropping those with outlying reprojection error");
  cmd->callback([args] {
    const CalibrationTarget target = parse_calibration_target(args->target);
    require_views_for_cameras(args->inputs, args->views);
    ImageCalibrationOptions options;
    options.max_views = args->views;
    options.calibration.model = parse_distortion_model(args->model);
    options.calibration.outliers.enabled = !args->keep_outliers;
    CalibrationOutputs outputs;
    outputs.camera_file = args->output;
    if (!args->ros_file.empty()) outputs.ros_file = args->ros_file;
    outputs.camera_name = args->camera_name;
    FrameSourceOptions source_options;
    source_options.every = args->every;
    const std::unique_ptr<FrameSource> source = open_frame_source(args->inputs, source_options);
    ProgressLine progress;
    const ImageCalibration calibration = calibrate_and_save(
        *source, target, options, outputs, [&](const DetectionProgress& p) { progress.show(p); });
    progress.end();
    write_calibration_report(std::cerr, calibration);
    std::cerr << "wrote " << outputs.camera_file.string() << ", "
              << coverage_image_path(outputs.camera_file).string();
    if (outputs.ros_file) std::cerr << ", " << outputs.ros_file->string();
    std::cerr << "\n";
    std::cout << as_written(calibration_json(calibration), args->full_precision).dump(2) << "\n";
    const auto unreadable = calibration.detected.unreadable_frames.size();
    if (unreadable > 0) throw UnreadableFrames(static_cast<int>(unreadable));
  });
  cmd->footer(std::string(kLengthHelp) + "\n" + kExitCodesHelp +
              "\nA calibration made with unreadable frames left out is written all the same.\n");
}

}  // namespace waymark::cli
