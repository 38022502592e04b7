// waymark: one camera and printed targets as a 6-DOF positioning system.
// The dispatch table below lists every subcommand; each is defined in its own file.

#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#include <waymark/core/error.h>

#include "commands.h"

namespace {

using AddCommand = void (*)(CLI::App&);
constexpr AddCommand kCommands[] = {
    waymark::cli::add_detect_command,    waymark::cli::add_pose_command,
    waymark::cli::add_render_command,    waymark::cli::add_print_command,
    waymark::cli::add_calibrate_command, waymark::cli::add_check_calibration_command,
    waymark::cli::add_demo_command,
};

constexpr int kExitFailure = 1;
constexpr int kExitUsage = 2;

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"waymark: camera + printed targets -> 6-DOF pose"};
  app.require_subcommand(1);
  for (AddCommand add : kCommands) add(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitUsage;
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
