// waymark: one camera and printed targets as a 6-DOF positioning system.
// The dispatch table below lists every subcommand; each is defined in its own file.

#include <exception>
#include <iostream>
#include <string>
#include <string_view>

#include <CLI/CLI.hpp>
#include <opencv2/core/utils/logger.hpp>

#include <waymark/core/error.h>

#include "commands.h"
#include "common_options.h"

namespace {

using AddCommand = void (*)(CLI::App&);
constexpr AddCommand kCommands[] = {
    waymark::cli::add_detect_command,    waymark::cli::add_pose_command,
    waymark::cli::add_render_command,    waymark::cli::add_print_command,
    waymark::cli::add_calibrate_command, waymark::cli::add_check_calibration_command,
    waymark::cli::add_demo_command,      waymark::cli::add_map_command,
};

constexpr int kExitFailure = 1;
constexpr int kExitUsage = 2;

// CLI11's parse errors worded like waymark's own: "error: ..." and where to read more.
std::string parse_failure_message(const CLI::App* app, const CLI::Error& e) {
  std::string message = std::string("error: ") + e.what() + "\n";
  if (app != nullptr && app->get_help_ptr() != nullptr) {
    message += "Run with " + app->get_help_ptr()->get_name() + " for more information.\n";
  }
  return message;
}

// The verbs, as the main help lists them.
std::string verb_list(const CLI::App& app) {
  std::string list;
  for (const CLI::App* verb : app.get_subcommands({})) {
    if (!list.empty()) list += ", ";
    list += verb->get_name();
  }
  return list;
}

// The first word that is not an option must be a verb. CLI11 would otherwise let `--help`
// after an unknown verb print the main help and exit 0, as if the verb existed.
bool names_unknown_verb(const CLI::App& app, int argc, char** argv, std::string* word) {
  if (argc < 2) return false;
  const std::string_view first = argv[1];
  if (first.empty() || first.front() == '-') return false;
  for (const CLI::App* verb : app.get_subcommands({})) {
    if (verb->check_name(std::string(first))) return false;
  }
  *word = first;
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  // OpenCV's own log lines ("[ WARN:0@0.005] ... can't open camera by index") repeat what
  // waymark's messages say in the user's terms; keep them off the terminal.
  cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT);
  CLI::App app{"waymark: camera + printed targets -> 6-DOF pose"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("waymark ") + WAYMARK_VERSION);
  app.failure_message(parse_failure_message);
  for (AddCommand add : kCommands) add(app);
  std::string unknown_verb;
  if (names_unknown_verb(app, argc, argv, &unknown_verb)) {
    std::cerr << "error: unknown command '" << unknown_verb << "'; the commands are "
              << verb_list(app) << " (waymark --help describes them)\n";
    return kExitUsage;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitUsage;
  } catch (const waymark::cli::UnreadableFrames& e) {
    std::cerr << "error: " << e.what() << "\n";
    return waymark::cli::kExitUnreadableFrames;
  } catch (const waymark::InvalidArgument& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitUsage;
  } catch (const waymark::Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitFailure;
  } catch (const std::exception& e) {
    std::cerr << "error: unexpected failure: " << e.what() << "\n";
    return kExitFailure;
  }
  return 0;
}
