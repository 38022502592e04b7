// waymark_bench_markers: detection rate, false positives, corner accuracy and speed of waymark's
// marker detector against AprilTag 3 (libapriltag) and OpenCV's aruco module, on the same seeded
// synthetic frames, single-threaded. See bench/README.md ("Markers").

#include <cstdint>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <waymark/core/error.h>

#include "buckets.h"
#include "frame_set.h"
#include "harness_main.h"
#include "marker_method.h"
#include "report.h"
#include "runner.h"

namespace waymark::bench {
namespace {

// Writes every frame as PNG, named by bucket, resolution and index as in the JSON's "frames",
// so a miss can be looked at.
void save_frames(const std::filesystem::path& dir, const Bucket& bucket, std::size_t index) {
  std::filesystem::create_directories(dir);
  for (std::size_t i = 0; i < bucket.frames.size(); ++i) {
    const std::filesystem::path path = dir / (std::to_string(index) + "_" + bucket.name + "_" +
                                              bucket.resolution + "_" + std::to_string(i) + ".png");
    if (!cv::imwrite(path.string(), bucket.frames[i].gray)) {
      throw IoError("cannot write the frame " + path.string() + "; check --save-frames");
    }
  }
}

int run(Mode mode, std::uint64_t seed, const RunOptions& run_options, const std::string& json_path,
        const std::string& frames_dir) {
  // Single-threaded: every OpenCV call runs on the calling thread (libapriltag is given
  // nthreads 1, waymark's detector runs with its default threads = 1).
  cv::setNumThreads(0);
  // waymark at its default and at the documented values of its speed knob that matter here.
  const std::vector<Method> methods = {waymark_method(1),  waymark_method(2),  waymark_method(4),
                                       apriltag_method(2), apriltag_method(1), opencv_method(false),
                                       opencv_method(true)};
  const std::vector<NaturalPhoto> photos = natural_photos();

  std::cout << "# waymark marker benchmark\n\nmode " << mode_name(mode) << ", seed " << seed << ", "
            << run_options.repeats
            << " timed calls per frame (median kept), correct = right family and id and every "
               "corner within "
            << run_options.tolerance_px << " px, single-threaded\n\n";
  const double load_at_begin = load_at_start(std::cout);
  for (const Method& m : methods) std::cout << "- " << m.name << ": " << m.settings << "\n";
  std::cout << "\n";

  nlohmann::json json;
  json["seed"] = seed;
  json["mode"] = mode_name(mode);
  json["repeats"] = run_options.repeats;
  json["tolerance_px"] = run_options.tolerance_px;
  for (const Method& m : methods) json["methods"][m.name] = m.settings;
  json["cells"] = nlohmann::json::array();

  const std::vector<BucketSpec> specs = bucket_specs(mode, seed);
  for (std::size_t b = 0; b < specs.size(); ++b) {
    const Bucket bucket = make_bucket(specs[b], photos);
    if (!frames_dir.empty()) save_frames(frames_dir, bucket, b);
    std::cerr << "[" << b + 1 << "/" << specs.size() << "] " << bucket.name << " at "
              << bucket.resolution << " (" << bucket.frames.size() << " frames)\n";
    const std::vector<Cell> cells = run_bucket(methods, bucket, run_options);
    print_markdown(std::cout, cells, "waymark");
    std::cout << std::flush;
    for (nlohmann::json& j : cells_to_json(cells, "waymark")) json["cells"].push_back(j);
  }
  finish_report(json, load_at_begin, json_path, std::cout);
  return 0;
}

}  // namespace
}  // namespace waymark::bench

int main(int argc, char** argv) {
  const waymark::bench::HarnessDescription description{
      "waymark marker benchmark: accuracy and speed against AprilTag 3 and OpenCV aruco",
      "bench_markers.json", "every bucket at 640x480 with few frames, for iterating"};
  return waymark::bench::harness_main(argc, argv, description, [](const auto& args) {
    waymark::bench::RunOptions run_options;
    run_options.repeats = args.repeats;
    const waymark::bench::Mode mode = waymark::bench::mode_of(args);
    return waymark::bench::run(mode, args.seed, run_options, args.json_path, args.frames_dir);
  });
}
