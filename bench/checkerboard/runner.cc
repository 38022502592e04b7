#include "runner.h"

#include <algorithm>
#include <chrono>
#include <iostream>
#include <string>

#include <waymark/core/error.h>

namespace waymark::bench {
namespace {

struct Timed {
  std::optional<Corners> corners;
  double ms = 0;
};

double call_ms(const DetectFn& detect, const cv::Mat& gray, std::optional<Corners>* out) {
  const auto start = std::chrono::steady_clock::now();
  std::optional<Corners> corners = detect(gray);
  const auto stop = std::chrono::steady_clock::now();
  if (out != nullptr) *out = std::move(corners);
  return std::chrono::duration<double, std::milli>(stop - start).count();
}

// The first call's result is the one scored; every method is deterministic, so the repeats
// only serve the timing.
Timed run_timed(const DetectFn& detect, const cv::Mat& gray, const RunOptions& options) {
  Timed timed;
  std::vector<double> times{call_ms(detect, gray, &timed.corners)};
  if (times.front() < options.single_call_ms) {
    for (int i = 1; i < options.repeats; ++i) times.push_back(call_ms(detect, gray, nullptr));
  }
  std::sort(times.begin(), times.end());
  timed.ms = times[times.size() / 2];
  return timed;
}

}  // namespace

void RunOptions::validate() const {
  if (repeats < 1)
    throw InvalidArgument("repeats must be at least 1, got " + std::to_string(repeats));
  if (single_call_ms < 0) {
    throw InvalidArgument("single_call_ms must not be negative, got " +
                          std::to_string(single_call_ms));
  }
  if (!(tolerance_px > 0)) {
    throw InvalidArgument("tolerance_px must be positive, got " + std::to_string(tolerance_px));
  }
}

std::vector<Cell> run_methods(const std::vector<Method>& methods, const CheckerboardGrid& grid,
                              const std::string& resolution, const std::vector<Frame>& board_frames,
                              const std::vector<Frame>& empty_frames, const RunOptions& options) {
  options.validate();
  std::vector<Cell> cells;
  std::vector<std::optional<DetectFn>> detectors;
  for (const Method& method : methods) {
    Cell cell;
    cell.method = method.name;
    cell.resolution = resolution;
    cell.grid = grid;
    detectors.push_back(method.for_grid(grid));
    cell.supported = detectors.back().has_value();
    cells.push_back(std::move(cell));
  }

  std::vector<const Frame*> frames;
  for (const Frame& f : board_frames) frames.push_back(&f);
  for (const Frame& f : empty_frames) frames.push_back(&f);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const Frame& frame = *frames[i];
    for (std::size_t m = 0; m < methods.size(); ++m) {
      if (!detectors[m]) continue;
      const Timed timed = run_timed(*detectors[m], frame.gray, options);
      FrameResult result;
      result.source = frame.source;
      result.has_board = frame.has_board();
      result.min_square_px = frame.min_square_px;
      result.found = timed.corners.has_value();
      result.ms = timed.ms;
      if (result.found && result.has_board) {
        result.score = score_detection(grid, *timed.corners, frame.truth_px, options.tolerance_px);
      }
      cells[m].frames.push_back(std::move(result));
    }
    if (i % 10 == 9) std::cerr << '.' << std::flush;
  }
  std::cerr << '\n';
  return cells;
}

}  // namespace waymark::bench
