// waymark_bench_boards: ChArUco corners on partly visible boards and calibration from them,
// waymark against OpenCV 4.6's aruco module in the same run, on seeded views rendered
// in-process, and ChArUco corners on OpenCV's tutorial photos. See bench/README.md ("ChArUco
// boards").

#include <iostream>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "harness_main.h"
#include "sections.h"

namespace waymark::bench {

CharucoCalibrationViewSpec bench_view_spec() {
  Distortion lens;
  lens.k1 = -0.25;
  lens.k2 = 0.08;
  CharucoCalibrationViewSpec spec;
  spec.camera = Camera(1000.0, 1003.0, 643.2, 357.9, 1280, 720, lens);
  spec.board.squares_x = 9;
  spec.board.squares_y = 6;
  spec.board.square_m = 0.03;
  spec.board.marker_m = 0.0225;
  spec.board.family = "aruco_6x6_250";
  return spec;
}

namespace {

int run(Mode mode, const HarnessArgs& args) {
  // Single-threaded: OpenCV on the calling thread, waymark's detector with 1 thread.
  cv::setNumThreads(0);
  std::cout << "# waymark ChArUco benchmark\n\nmode " << mode_name(mode) << ", seed " << args.seed
            << ", single-threaded\n\n";
  const double load_at_begin = load_at_start(std::cout);
  nlohmann::json json;
  json["seed"] = args.seed;
  json["mode"] = mode_name(mode);
  json["repeats"] = args.repeats;
  const auto wanted = [&](const char* section) {
    return args.section.empty() || args.section == section;
  };
  if (wanted("corners")) json["cells"] = run_corners(mode, args.seed, args.repeats, std::cout);
  if (wanted("calibration")) json["calibration"] = run_calibration(mode, args.seed, std::cout);
  if (wanted("photos")) json["photos"] = run_photos(args.repeats, std::cout);
  finish_report(json, load_at_begin, args.json_path, std::cout);
  return 0;
}

}  // namespace
}  // namespace waymark::bench

int main(int argc, char** argv) {
  const waymark::bench::HarnessDescription description{
      "waymark ChArUco benchmark: corners on partly visible boards, calibration from them and "
      "corners on OpenCV's tutorial photos, against OpenCV 4.6's aruco module",
      "bench_boards.json",
      "20 corner views and 2 calibration sets (the photos as ever), for iterating",
      5,
      {"corners", "calibration", "photos"}};
  return waymark::bench::harness_main(argc, argv, description, [](const auto& args) {
    const waymark::bench::Mode mode = waymark::bench::mode_of(args);
    return waymark::bench::run(mode, args);
  });
}
