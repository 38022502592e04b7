// waymark_bench_checkerboard: accuracy and speed of waymark's checkerboard detector against
// OpenCV (findChessboardCorners, with and without FAST_CHECK; findChessboardCornersSB) and
// mrgingham, on the same seeded synthetic frames. See bench/README.md.

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <waymark/core/error.h>

#include "frame_set.h"
#include "harness_main.h"
#include "method.h"
#include "report.h"
#include "runner.h"

namespace waymark::bench {
namespace {

struct Resolution {
  int width_px;
  int height_px;
  std::string name() const { return std::to_string(width_px) + "x" + std::to_string(height_px); }
};

// What a mode (harness_main.h) runs.
struct ModeSettings {
  std::string name;
  std::vector<Resolution> resolutions;
  int board_frames_9x6 = 0;       // per resolution
  int board_frames_10x10 = 0;     // per resolution
  int rendered_empty_frames = 0;  // per resolution
  int photos = 0;                 // how many of the natural photos join the frames without a board
};

// The numbers we quote: ~6 minutes of CPU on the 2-core reference machine, most of it in
// findChessboardCornersSB (0.4-1.3 s a call) and in findChessboardCorners on frames where it
// fails (up to several seconds a call).
ModeSettings full_mode() { return {"full", {{640, 480}, {1280, 720}}, 40, 25, 6, 12}; }
// 640x480 only: OpenCV's finders alone take ~1 s per 1280x720 frame.
ModeSettings quick_mode() { return {"quick", {{640, 480}}, 12, 8, 2, 3}; }
// A tiny set for the ctest smoke test: checks that everything runs, not the numbers.
ModeSettings smoke_mode() { return {"smoke", {{320, 240}}, 1, 1, 1, 0}; }

// Writes every frame as PNG, named by resolution, grid and index as in the JSON's "frames", so
// a miss can be looked at.
void save_frames(const std::filesystem::path& dir, const std::string& prefix,
                 const std::vector<Frame>& frames) {
  std::filesystem::create_directories(dir);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const std::filesystem::path path = dir / (prefix + "_" + std::to_string(i) + ".png");
    if (!cv::imwrite(path.string(), frames[i].gray)) {
      throw IoError("cannot write the frame " + path.string() + "; check --save-frames");
    }
  }
}

int run(const ModeSettings& mode, std::uint64_t seed, const RunOptions& run_options,
        const std::string& json_path, const std::string& frames_dir) {
  // Single-threaded, so every method is measured as one core runs it (OpenCV and mrgingham
  // would otherwise spread some calls over a thread pool and the others would not).
  cv::setNumThreads(0);

  const std::vector<Method> methods = {opencv_classic_method(false), opencv_classic_method(true),
                                       opencv_sb_method(), mrgingham_method(), waymark_method()};
  const std::vector<NaturalPhoto> photos = natural_photos();
  const double square_m = 0.025;

  std::cout << "# waymark checkerboard benchmark\n\nmode " << mode.name << ", seed " << seed << ", "
            << run_options.repeats << " timed calls per frame (1 when a call takes over "
            << run_options.single_call_ms << " ms), correct = every corner within "
            << run_options.tolerance_px
            << " px, single-threaded (cv::setNumThreads(0): every OpenCV call, also inside "
               "mrgingham, runs on the calling thread)\n\n";
  const double load_at_begin = load_at_start(std::cout);
  for (const Method& m : methods) std::cout << "- " << m.name << ": " << m.settings << "\n";
  std::cout << "\n";

  nlohmann::json json;
  json["seed"] = seed;
  json["mode"] = mode.name;
  json["repeats"] = run_options.repeats;
  json["tolerance_px"] = run_options.tolerance_px;
  json["square_m"] = square_m;
  for (const Method& m : methods) json["methods"][m.name] = m.settings;
  json["cells"] = nlohmann::json::array();

  for (std::size_t r = 0; r < mode.resolutions.size(); ++r) {
    const Resolution& res = mode.resolutions[r];
    const std::uint64_t res_seed = seed + 1000003ULL * (r + 1);
    std::cerr << "rendering " << res.name() << "\n";
    const std::vector<Frame> empty = make_empty_frames(
        res.width_px, res.height_px, mode.rendered_empty_frames,
        {photos.begin(), photos.begin() + std::min<std::size_t>(mode.photos, photos.size())},
        res_seed);
    if (!frames_dir.empty()) save_frames(frames_dir, res.name() + "_empty", empty);
    for (const auto& [grid, count] :
         {std::pair{CheckerboardGrid{9, 6}, mode.board_frames_9x6},
          std::pair{CheckerboardGrid{10, 10}, mode.board_frames_10x10}}) {
      const std::uint64_t set_seed = res_seed + 7919ULL * static_cast<std::uint64_t>(grid.cols);
      const std::vector<Frame> boards = render_board_frames(
          {grid, square_m, res.width_px, res.height_px, count, set_seed}, photos);
      if (!frames_dir.empty()) {
        save_frames(frames_dir,
                    res.name() + "_" + std::to_string(grid.cols) + "x" + std::to_string(grid.rows),
                    boards);
      }
      std::cerr << "running " << grid.cols << "x" << grid.rows << " at " << res.name() << " ("
                << boards.size() << " with a board, " << empty.size() << " without)\n";
      const std::vector<Cell> cells =
          run_methods(methods, grid, res.name(), boards, empty, run_options);
      print_markdown(std::cout, cells, "waymark");
      std::cout << std::flush;
      for (nlohmann::json& j : cells_to_json(cells, "waymark")) json["cells"].push_back(j);
    }
  }
  finish_report(json, load_at_begin, json_path, std::cout);
  return 0;
}

}  // namespace
}  // namespace waymark::bench

int main(int argc, char** argv) {
  const waymark::bench::HarnessDescription description{
      "waymark checkerboard benchmark: accuracy and speed against OpenCV and mrgingham",
      "bench_checkerboard.json", "a small set that runs in under a minute"};
  return waymark::bench::harness_main(argc, argv, description, [](const auto& args) {
    waymark::bench::RunOptions run_options;
    run_options.repeats = args.repeats;
    const waymark::bench::Mode mode = waymark::bench::mode_of(args);
    const waymark::bench::ModeSettings settings =
        mode == waymark::bench::Mode::kSmoke   ? waymark::bench::smoke_mode()
        : mode == waymark::bench::Mode::kQuick ? waymark::bench::quick_mode()
                                               : waymark::bench::full_mode();
    return waymark::bench::run(settings, args.seed, run_options, args.json_path, args.frames_dir);
  });
}
