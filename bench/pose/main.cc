// waymark_bench_pose: single-marker pose accuracy against AprilTag 3 and OpenCV, the AGV
// set-up's inter-marker distances, the planar ambiguity, and what solving costs against
// detecting, on seeded frames rendered in-process, and poses on ViSP's AprilTag images. See
// bench/README.md ("Marker poses").

#include <iostream>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "harness_main.h"
#include "sections.h"

namespace waymark::bench {

namespace {

int run(Mode mode, const HarnessArgs& args) {
  // Single-threaded: OpenCV on the calling thread; libapriltag and waymark run with 1 thread.
  cv::setNumThreads(0);
  std::cout << "# waymark marker pose benchmark\n\nmode " << mode_name(mode) << ", seed "
            << args.seed << ", single-threaded\n\n";
  const double load_at_begin = load_at_start(std::cout);
  nlohmann::json json;
  json["seed"] = args.seed;
  json["mode"] = mode_name(mode);
  json["repeats"] = args.repeats;
  const auto wanted = [&](const char* section) {
    return args.section.empty() || args.section == section;
  };
  if (wanted("accuracy")) json["cells"] = run_accuracy(mode, args.seed, std::cout);
  if (wanted("agv")) json["agv"] = run_agv(mode, args.seed, std::cout);
  if (wanted("ambiguity")) json["ambiguity"] = run_ambiguity(mode, args.seed, std::cout);
  if (wanted("speed")) json["speed"] = run_speed(mode, args.seed, args.repeats, std::cout);
  if (wanted("visp")) json["visp"] = run_visp(mode, std::cout);
  finish_report(json, load_at_begin, args.json_path, std::cout);
  return 0;
}

}  // namespace
}  // namespace waymark::bench

int main(int argc, char** argv) {
  const waymark::bench::HarnessDescription description{
      "waymark marker pose benchmark: accuracy against AprilTag 3 and OpenCV, the AGV set-up, "
      "ambiguity, solve/detect time and ViSP's images",
      "bench_pose.json",
      "640x480 only and fewer frames, for iterating",
      5,
      {"accuracy", "agv", "ambiguity", "speed", "visp"}};
  return waymark::bench::harness_main(argc, argv, description, [](const auto& args) {
    const waymark::bench::Mode mode = waymark::bench::mode_of(args);
    return waymark::bench::run(mode, args);
  });
}
