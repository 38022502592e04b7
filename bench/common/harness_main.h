#pragma once
// What every benchmark harness's main() shares: the command line (--quick, --smoke, --seed,
// --json, --save-frames, --repeats, --section), the exit codes of every waymark tool (0, 2 for
// usage, 1 for failures with "error: ..."), the machine's load in the report, and the atomic JSON
// write.

#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace waymark::bench {

struct HarnessArgs {
  bool quick = false;
  bool smoke = false;
  std::uint64_t seed = 20261214;
  std::string json_path;
  std::string frames_dir;  // empty: frames are not saved
  int repeats = 3;         // timed calls per frame, the median kept
  std::string section;     // empty: every section; else only the one of this name
};

// How much a harness runs, from --quick and --smoke.
enum class Mode {
  kFull,   // the numbers we quote
  kQuick,  // fewer frames (and, for some harnesses, one resolution), for iterating
  kSmoke,  // a tiny run for ctest: checks the harness, not the numbers
};
Mode mode_of(const HarnessArgs& args);
std::string mode_name(Mode mode);  // "full", "quick", "smoke": the report's "mode"

struct HarnessDescription {
  std::string title;              // the --help line
  std::string default_json_path;  // e.g. "bench_markers.json"
  std::string quick_help;         // what --quick runs
  int default_repeats = 3;
  // The harness's section names, for --section; empty: the harness has no --section.
  std::vector<std::string> sections = {};
};

// Parses the command line and calls `run`; returns main()'s exit code. Exceptions from `run`
// (waymark::Error, filesystem and OpenCV errors of the output paths) print "error: ..." and give 1.
int harness_main(int argc, char** argv, const HarnessDescription& description,
                 const std::function<int(const HarnessArgs&)>& run);

// The 1-minute load average (Linux /proc/loadavg), or -1 where there is none: timings taken while
// other processes compete for the cores are slower and noisier, so reports say how busy it was.
double load_average();

// Atomically, so a failed run never leaves half a report over the last good one.
void write_json_report(const std::string& path, const nlohmann::json& json);

// A report's first and last words on the machine: load_at_start() prints the load average and the
// cores and returns the load; finish_report() records both loads in `json`, prints the load at the
// end and writes the report to `path` (write_json_report), saying where.
double load_at_start(std::ostream& out);
void finish_report(nlohmann::json& json, double load_at_start, const std::string& path,
                   std::ostream& out);

}  // namespace waymark::bench
