#include "common_options.h"

#include <iostream>

namespace waymark::cli {

CLI::Option* add_checkerboard_target_option(CLI::App& cmd, std::string& target, bool required) {
  CLI::Option* option = cmd.add_option("--target", target,
                                       "checkerboard:COLSxROWS:SQUARE, COLSxROWS inner corners, "
                                       "e.g. checkerboard:9x6:25mm");
  if (required) option->required();
  return option;
}

void add_camera_option(CLI::App& cmd, std::string& camera_file) {
  cmd.add_option("--camera", camera_file,
                 "camera intrinsics: OpenCV calibration YAML or ROS camera_info YAML")
      ->required();
}

void add_inputs_option(CLI::App& cmd, std::vector<std::string>& inputs, bool live) {
  cmd.add_option("inputs", inputs,
                 live ? "image files, folders, video files or camera:N"
                      : "image files, folders of images or video files")
      ->required();
}

ProgressLine::~ProgressLine() { end(); }

void ProgressLine::show(const DetectionProgress& progress) {
  std::cerr << "\rdetecting: " << progress.frames_read << " frames, " << progress.views_found
            << " with the board" << std::flush;
  open_ = true;
}

void ProgressLine::end() {
  if (open_) std::cerr << "\n";
  open_ = false;
}

}  // namespace waymark::cli
