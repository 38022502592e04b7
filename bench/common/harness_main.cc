#include "harness_main.h"

#include <exception>
#include <fstream>
#include <iostream>
#include <thread>

#include <CLI/CLI.hpp>

#include <waymark/io/atomic_file.h>

namespace waymark::bench {

int harness_main(int argc, char** argv, const HarnessDescription& description,
                 const std::function<int(const HarnessArgs&)>& run) {
  CLI::App app{description.title};
  HarnessArgs args;
  args.json_path = description.default_json_path;
  args.repeats = description.default_repeats;
  app.add_flag("--quick", args.quick, description.quick_help);
  app.add_flag("--smoke", args.smoke, "a tiny set that only checks the harness runs (for ctest)");
  app.add_option("--seed", args.seed, "seed of the frame sets")->capture_default_str();
  app.add_option("--json", args.json_path, "where to write the JSON report")->capture_default_str();
  app.add_option("--save-frames", args.frames_dir,
                 "also write every frame as PNG into this folder");
  app.add_option("--repeats", args.repeats, "timed calls per frame (median kept)")
      ->capture_default_str()
      ->check(CLI::Range(1, 100));
  if (!description.sections.empty()) {
    app.add_option("--section", args.section, "run only this section (the JSON holds only it)")
        ->check(CLI::IsMember(description.sections));
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help exits 0; a usage error exits 2, as every waymark tool does.
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    return run(args);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

double load_average() {
  std::ifstream in("/proc/loadavg");
  double load = -1;
  if (!(in >> load)) return -1;
  return load;
}

void write_json_report(const std::string& path, const nlohmann::json& json) {
  write_file_atomically(path, json.dump(1) + "\n");
}

Mode mode_of(const HarnessArgs& args) {
  return args.smoke ? Mode::kSmoke : args.quick ? Mode::kQuick : Mode::kFull;
}

std::string mode_name(Mode mode) {
  switch (mode) {
    case Mode::kFull:
      return "full";
    case Mode::kQuick:
      return "quick";
    case Mode::kSmoke:
      return "smoke";
  }
  return "full";
}

double load_at_start(std::ostream& out) {
  const double load = load_average();
  out << "load average at start: " << load << " (" << std::thread::hardware_concurrency()
      << " cores)\n\n";
  return load;
}

void finish_report(nlohmann::json& json, double load_at_start, const std::string& path,
                   std::ostream& out) {
  const double load_at_end = load_average();
  json["load_average_start"] = load_at_start;
  json["load_average_end"] = load_at_end;
  out << "load average at end: " << load_at_end << "\n";
  write_json_report(path, json);
  out << "JSON written to " << path << "\n";
}

}  // namespace waymark::bench
