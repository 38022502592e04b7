#include "common_options.h"

#include <unistd.h>

#include <iostream>

#include <waymark/boards/target_spec.h>
#include <waymark/io/frame_source.h>
#include <waymark/io/result_writer.h>
#include <waymark/sim/board_file.h>

namespace waymark::cli {

CLI::Option* add_checkerboard_target_option(CLI::App& cmd, std::string& target, bool required) {
  CLI::Option* option = cmd.add_option("--target", target,
                                       "checkerboard:COLSxROWS:SQUARE, COLSxROWS inner corners, "
                                       "e.g. checkerboard:9x6:25mm");
  if (required) option->required();
  return option;
}

void add_calibration_target_option(CLI::App& cmd, std::string& target) {
  cmd.add_option("--target", target,
                 "checkerboard:COLSxROWS:SQUARE (COLSxROWS inner corners, every one in view), e.g. "
                 "checkerboard:9x6:25mm, or charuco:COLSxROWS:SQUARE:MARKER:FAMILY (COLSxROWS "
                 "squares; views may show part of the board), e.g. "
                 "charuco:5x7:40mm:30mm:aruco_6x6_250")
      ->required();
}

BoardSpec load_board_target(const std::string& target) {
  if (!is_yaml_target(target)) return parse_board_spec(target);
  try {
    return load_board_file(target);
  } catch (const FormatError& e) {
    throw InvalidArgument(e.what());
  }
}

void add_camera_option(CLI::App& cmd, std::string& camera_file) {
  cmd.add_option("--camera", camera_file,
                 "camera intrinsics: OpenCV calibration YAML or ROS camera_info YAML")
      ->required();
}

void add_inputs_option(CLI::App& cmd, std::vector<std::string>& inputs) {
  cmd.add_option("inputs", inputs, "image files, folders, video files or camera:N")->required();
}

void add_views_option(CLI::App& cmd, int& views) {
  cmd.add_option("--views", views,
                 "stop once this many views with the whole board are found (0: read every "
                 "frame); needed with camera:N, e.g. --views 30 --every 15")
      ->check(at_least(0))
      ->capture_default_str();
}

void require_views_for_cameras(const std::vector<std::string>& inputs, int views) {
  if (views > 0) return;
  for (const std::string& input : inputs) {
    if (names_camera(input)) {
      throw InvalidArgument(input +
                            " never ends: give --views N, the number of board views to "
                            "collect (e.g. --views 30 --every 15 for views half a second apart)");
    }
  }
}

void add_full_precision_flag(CLI::App& cmd, bool& full_precision) {
  cmd.add_flag("--full-precision", full_precision,
               "JSON numbers with every digit computed; by default rounded to 1e-4 px, 1e-6 m, "
               "1e-3 mm, 1e-6 s, 1e-4 degrees, 1e-3 ms and 1e-6 for rvec and quaternions");
}

nlohmann::json as_written(const nlohmann::json& record, bool full_precision) {
  return full_precision ? record : rounded_by_unit(record);
}

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

void add_every_option(CLI::App& cmd, int& every) {
  cmd.add_option("--every", every, "use every N-th frame (thins out a video)")
      ->check(at_least(1))
      ->capture_default_str();
}

CLI::Validator at_least(int minimum) {
  return CLI::Validator(
      [minimum](std::string& text) -> std::string {
        int value = 0;
        if (!CLI::detail::lexical_cast(text, value) || value < minimum) {
          return "must be at least " + std::to_string(minimum) + " (got " + text + ")";
        }
        return {};
      },
      ">=" + std::to_string(minimum));
}

CLI::Validator in_range(int minimum, int maximum) {
  return CLI::Validator(
      [minimum, maximum](std::string& text) -> std::string {
        int value = 0;
        if (!CLI::detail::lexical_cast(text, value) || value < minimum || value > maximum) {
          return "must be " + std::to_string(minimum) + " to " + std::to_string(maximum) +
                 " (got " + text + ")";
        }
        return {};
      },
      std::to_string(minimum) + "-" + std::to_string(maximum));
}

UnreadableFrames::UnreadableFrames(int count)
    : Error(std::to_string(count) + (count == 1 ? " frame" : " frames") +
            " could not be read (see \"error\" in the records or the report); every other "
            "frame was processed") {}

namespace {

void write_status(std::ostream& out, const DetectionProgress& progress) {
  out << "detecting: " << progress.frames_read << " frames, " << progress.views_found
      << " with the board";
}

}  // namespace

ProgressLine::ProgressLine() : ProgressLine(std::cerr, ::isatty(STDERR_FILENO) == 1) {}

ProgressLine::ProgressLine(std::ostream& out, bool terminal) : out_(out), terminal_(terminal) {}

ProgressLine::~ProgressLine() { end(); }

void ProgressLine::show(const DetectionProgress& progress) {
  if (terminal_) {
    out_ << "\r";
    write_status(out_, progress);
    out_ << std::flush;
    open_ = true;
    return;
  }
  unshown_ = progress;
  if (progress.frames_read % kLinesEvery == 0) {
    write_status(out_, progress);
    out_ << "\n";
    unshown_.reset();
  }
}

void ProgressLine::end() {
  if (open_) out_ << "\n";
  open_ = false;
  if (unshown_) {
    write_status(out_, *unshown_);
    out_ << "\n";
    unshown_.reset();
  }
}

}  // namespace waymark::cli
