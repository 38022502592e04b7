#pragma once
// The CLI's subcommands. Each lives in its own file and adds itself to the parent app; its
// callback throws waymark::Error for bad input, which main() turns into "error: ..." and a
// non-zero exit.

#include <CLI/CLI.hpp>

namespace waymark::cli {

void add_detect_command(CLI::App& app);
void add_pose_command(CLI::App& app);
void add_render_command(CLI::App& app);
void add_print_command(CLI::App& app);
void add_calibrate_command(CLI::App& app);
void add_check_calibration_command(CLI::App& app);
void add_demo_command(CLI::App& app);
void add_map_command(CLI::App& app);

}  // namespace waymark::cli
