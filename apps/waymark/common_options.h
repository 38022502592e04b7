#pragma once
// What several subcommands share, worded once: the target, camera and input options, and the
// progress line of the commands that detect over many images.

#include <chrono>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <waymark/boards/marker_board.h>
#include <waymark/calib/view_detection.h>
#include <waymark/core/error.h>

namespace waymark::cli {

// The marker-size convention (markers/family.h, "Marker size"; marker_spec.h), worded once for the
// help of every command that takes a marker spec or family. AprilTag 3 sizes the reversed-border
// families by a smaller square than waymark does; a user who misses it gets distances 5/9 of the
// true ones (apriltag_41h12).
inline constexpr const char* kMarkerSizeHelp =
    "A marker's size is the side of its printed square (outer edge of the outermost cells), for\n"
    "every family. AprilTag 3 sizes apriltag_41h12, _52h13, _circle*, _custom48h12 by their\n"
    "smaller border square; give that as SIDE border=LENGTH: marker:apriltag_41h12:0:border=50mm\n"
    "prints the same 90mm square as marker:apriltag_41h12:0:90mm.";

// The unit rule, for the help of every command that takes a length.
inline constexpr const char* kLengthHelp =
    "Lengths carry their unit: 25mm, 2.5cm or 0.025m (a bare number is refused).";

// Thrown once a run has done everything it could while some frames could not be read (a corrupt
// or truncated image); their records or the report say which and why. main() exits with
// kExitUnreadableFrames, so a script can tell a partial run from a whole one.
class UnreadableFrames : public Error {
 public:
  explicit UnreadableFrames(int count);
};
inline constexpr int kExitUnreadableFrames = 3;

// The exit codes, for the help of every command that reads frames.
inline constexpr const char* kExitCodesHelp =
    "Exit codes: 0 done; 1 failed; 2 bad usage; 3 done, but some frames could not be read\n"
    "(a corrupt or truncated image: its record carries \"error\" and the run goes on).";

// `required` false for commands that can look for other targets instead (detect --family).
CLI::Option* add_checkerboard_target_option(CLI::App& cmd, std::string& target,
                                            bool required = true);
// --target for calibrate and check-calibration: a checkerboard or a ChArUco board.
void add_calibration_target_option(CLI::App& cmd, std::string& target);

// A board of markers from --target: its spec string (boards/target_spec.h) or its board file
// (sim/board_file.h, a target ending in .yaml or .yml). A bad spec or a bad value in the file is
// an InvalidArgument naming it (exit 2), an unreadable file an IoError (exit 1).
BoardSpec load_board_target(const std::string& target);
void add_camera_option(CLI::App& cmd, std::string& camera_file);
void add_inputs_option(CLI::App& cmd, std::vector<std::string>& inputs);
// --views N: how many views with a board calibrate and check-calibration collect before they stop
// reading, which a camera (camera:N, whose frames never end) needs; 0 reads every frame.
void add_views_option(CLI::App& cmd, int& views);
// Throws InvalidArgument when an input is a camera and `views` sets no end.
void require_views_for_cameras(const std::vector<std::string>& inputs, int views);
// --full-precision: JSON numbers as computed, instead of rounded to their unit's meaningful
// digits (rounded_by_unit).
void add_full_precision_flag(CLI::App& cmd, bool& full_precision);
// The record as the user asked for it: rounded by unit unless full precision was asked for.
nlohmann::json as_written(const nlohmann::json& record, bool full_precision);

// Milliseconds since `start`, for a record's detect_ms and solve_ms.
double ms_since(std::chrono::steady_clock::time_point start);

// --every N (use every N-th frame), shared by the commands that read many frames.
void add_every_option(CLI::App& cmd, int& every);

// A check that names the option the user typed: "--threads: must be at least 1 (got 0)".
CLI::Validator at_least(int minimum);
// The same with an upper bound: "--decimate: must be 1 to 8 (got 9)".
CLI::Validator in_range(int minimum, int maximum);

// Progress on stderr as detection goes on. On a terminal, one status line rewritten in place and
// ended (a line break) when the object goes away, so whatever is printed next, a report or an
// error message, starts on a line of its own. Into a file or a pipe, where rewriting would pile
// every update into one line, a plain line every kLinesEvery frames and one for the last.
class ProgressLine {
 public:
  static constexpr int kLinesEvery = 50;
  ProgressLine();
  // For tests: the output and whether it is a terminal, instead of stderr's.
  ProgressLine(std::ostream& out, bool terminal);
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;
  ~ProgressLine();

  void show(const DetectionProgress& progress);
  void end();

 private:
  std::ostream& out_;
  bool terminal_;
  bool open_ = false;                         // a terminal line waits for its line break
  std::optional<DetectionProgress> unshown_;  // the latest status not yet written as a line
};

}  // namespace waymark::cli
