#pragma once
// What several subcommands share, worded once: the target, camera and input options, and the
// progress line of the commands that detect over many images.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <waymark/calib/view_detection.h>

namespace waymark::cli {

// `required` false for commands that can look for other targets instead (detect --family).
CLI::Option* add_checkerboard_target_option(CLI::App& cmd, std::string& target,
                                            bool required = true);
void add_camera_option(CLI::App& cmd, std::string& camera_file);
// `live` says whether camera:N makes sense for the command (not for calibration).
void add_inputs_option(CLI::App& cmd, std::vector<std::string>& inputs, bool live);

// One status line on stderr, rewritten in place as detection goes on; it is ended (a line
// break) when the object goes away, so whatever is printed next, a report or an error
// message, starts on a line of its own.
class ProgressLine {
 public:
  ProgressLine() = default;
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;
  ~ProgressLine();

  void show(const DetectionProgress& progress);
  void end();

 private:
  bool open_ = false;
};

}  // namespace waymark::cli
