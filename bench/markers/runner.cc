#include "runner.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <optional>

#include <waymark/core/error.h>

namespace waymark::bench {
namespace {

struct Timed {
  std::vector<Detection> detections;
  double ms = 0;
};

// The first call's result is the one scored; every method is deterministic, so the repeats
// only serve the timing.
Timed run_timed(const DetectFn& detect, const cv::Mat& gray, int repeats) {
  Timed timed;
  std::vector<double> times;
  for (int i = 0; i < repeats; ++i) {
    const auto start = std::chrono::steady_clock::now();
    std::vector<Detection> detections = detect(gray);
    const auto stop = std::chrono::steady_clock::now();
    if (i == 0) timed.detections = std::move(detections);
    times.push_back(std::chrono::duration<double, std::milli>(stop - start).count());
  }
  std::sort(times.begin(), times.end());
  timed.ms = times[times.size() / 2];
  return timed;
}

}  // namespace

void RunOptions::validate() const {
  if (repeats < 1) {
    throw InvalidArgument("repeats must be at least 1, got " + std::to_string(repeats));
  }
  if (!(tolerance_px > 0)) {
    throw InvalidArgument("tolerance_px must be positive, got " + std::to_string(tolerance_px));
  }
}

std::vector<Cell> run_bucket(const std::vector<Method>& methods, const Bucket& bucket,
                             const RunOptions& options) {
  options.validate();
  std::vector<Cell> cells;
  std::vector<std::optional<DetectFn>> detectors;
  for (const Method& method : methods) {
    Cell cell;
    cell.method = method.name;
    cell.bucket = bucket.name;
    cell.resolution = bucket.resolution;
    cell.families = bucket.families;
    cell.corner_truth = bucket.corner_truth;
    for (const std::string& family : bucket.families) {
      if (method.reads(family)) cell.families_read.push_back(family);
    }
    detectors.emplace_back();
    try {
      if (!cell.families_read.empty()) detectors.back() = method.for_families(cell.families_read);
    } catch (const std::exception& e) {
      ++cell.errors;
      cell.first_error = e.what();
    }
    cell.supported = detectors.back().has_value();
    cells.push_back(std::move(cell));
  }
  for (const Frame& frame : bucket.frames) {
    for (std::size_t m = 0; m < methods.size(); ++m) {
      if (!detectors[m]) continue;
      const std::vector<std::string>& read = cells[m].families_read;
      const auto is_read = [&](const std::string& family) {
        return std::find(read.begin(), read.end(), family) != read.end();
      };
      std::vector<TruthMarker> truth;
      for (const TruthMarker& marker : frame.markers) {
        if (is_read(marker.family)) truth.push_back(marker);
      }
      std::vector<PhotoMarker> printed;
      for (const PhotoMarker& marker : frame.printed) {
        if (is_read(marker.family)) printed.push_back(marker);
      }
      FrameResult result;
      result.source = frame.source;
      Timed timed;
      try {
        timed = run_timed(*detectors[m], frame.gray, options.repeats);
      } catch (const std::exception& e) {
        // A method that throws finds nothing on that frame; the report counts the errors.
        if (cells[m].errors++ == 0) cells[m].first_error = e.what();
        result.error = true;
      }
      result.detections = static_cast<int>(timed.detections.size());
      result.ms = timed.ms;
      result.score = bucket.corner_truth
                         ? score_frame(timed.detections, truth, options.tolerance_px)
                         : score_printed_ids(timed.detections, printed);
      result.found = std::move(timed.detections);
      cells[m].frames.push_back(std::move(result));
    }
  }
  return cells;
}

}  // namespace waymark::bench
