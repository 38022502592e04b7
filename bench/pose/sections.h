#pragma once
// The benchmark's five sections (bench/README.md, "Marker poses"). Each renders its own seeded
// frames in-process (section 5 reads ViSP's images), runs the methods on them, prints its Markdown
// to `out` and returns its JSON.

#include <cstdint>
#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "harness_main.h"

namespace waymark::bench {

// A frame's seed: sections, cells and frames never share one (random_marker_view's views from
// nearby seeds are independent).
inline std::uint64_t frame_seed(std::uint64_t seed, int section, int cell, int frame) {
  return seed + 10'000'000ull * static_cast<std::uint64_t>(section) +
         10'000ull * static_cast<std::uint64_t>(cell) + static_cast<std::uint64_t>(frame);
}

// 1. Single markers over distance, tilt, noise and blur buckets: pose errors per method.
// Returns the cells (one per resolution, family, bucket and method).
nlohmann::json run_accuracy(Mode mode, std::uint64_t seed, std::ostream& out);
// 2. The AGV set-up: six 50 mm markers on an A4 sheet, the 15 inter-marker distances.
nlohmann::json run_agv(Mode mode, std::uint64_t seed, std::ostream& out);
// 3. Small, far, nearly frontal markers: how often each method picks the wrong solution, and
// waymark's ambiguous flag.
nlohmann::json run_ambiguity(Mode mode, std::uint64_t seed, std::ostream& out);
// 4. Solving every marker's pose of a frame against detecting the frame (waymark).
nlohmann::json run_speed(Mode mode, std::uint64_t seed, int repeats, std::ostream& out);
// 5. ViSP's AprilTag images (visp_apriltag.h): renders against their true poses (640x480, and
// 1920x1080 but in smoke mode), the photo against ViSP's own estimate. Returns a cell per set,
// family and method, plus each method's over every family it reads ("all read").
nlohmann::json run_visp(Mode mode, std::ostream& out);

}  // namespace waymark::bench
