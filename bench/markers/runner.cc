#include "runner.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <map>
#include <string>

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

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

// The families searched on `frame` (its own, else the bucket's) that `method` reads.
std::vector<std::string> families_read(const Method& method, const Bucket& bucket,
                                       const Frame& frame) {
  std::vector<std::string> read;
  for (const std::string& family : frame.families.empty() ? bucket.families : frame.families) {
    if (method.reads(family)) read.push_back(family);
  }
  return read;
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
  // Per method, a detector per set of families it reads on some frame (one for most buckets, one
  // per family on ViSP's renders), all built before anything is timed.
  std::vector<std::map<std::vector<std::string>, DetectFn>> detectors(methods.size());
  for (std::size_t m = 0; m < methods.size(); ++m) {
    Cell cell;
    cell.method = methods[m].name;
    cell.bucket = bucket.name;
    cell.resolution = bucket.resolution;
    cell.note = bucket.note;
    cell.families = bucket.families;
    cell.corner_truth = bucket.corner_truth;
    cell.bucket_frames = static_cast<int>(bucket.frames.size());
    for (const Frame& frame : bucket.frames) {
      const std::vector<std::string> read = families_read(methods[m], bucket, frame);
      if (read.empty() || detectors[m].count(read) > 0) continue;
      try {
        detectors[m].emplace(read, methods[m].for_families(read));
      } catch (const std::exception& e) {
        if (cell.errors++ == 0) cell.first_error = e.what();
      }
    }
    for (const std::string& family : bucket.families) {
      if (std::any_of(detectors[m].begin(), detectors[m].end(),
                      [&](const auto& d) { return contains(d.first, family); })) {
        cell.families_read.push_back(family);
      }
    }
    cell.supported = !detectors[m].empty();
    cells.push_back(std::move(cell));
  }
  for (std::size_t i = 0; i < bucket.frames.size(); ++i) {
    const Frame& frame = bucket.frames[i];
    for (std::size_t m = 0; m < methods.size(); ++m) {
      const auto detector = detectors[m].find(families_read(methods[m], bucket, frame));
      if (detector == detectors[m].end()) continue;
      // Scored on the markers of the families it searched; every other marker in view is one
      // that nothing may be reported at.
      std::vector<TruthMarker> truth;
      std::vector<TruthMarker> unsearched;
      for (const TruthMarker& marker : frame.markers) {
        (contains(detector->first, marker.family) ? truth : unsearched).push_back(marker);
      }
      // A photo without corner truth: the printed markers of the families it searched.
      std::vector<PhotoMarker> printed;
      for (const PhotoMarker& marker : frame.printed) {
        if (contains(detector->first, marker.family)) printed.push_back(marker);
      }
      FrameResult result;
      result.frame = static_cast<int>(i);
      result.source = frame.source;
      Timed timed;
      try {
        timed = run_timed(detector->second, frame.gray, options.repeats);
      } catch (const std::exception& e) {
        // A method that throws finds nothing on that frame; the report counts the errors.
        if (cells[m].errors++ == 0) cells[m].first_error = e.what();
        result.error = true;
      }
      result.detections = static_cast<int>(timed.detections.size());
      result.ms = timed.ms;
      result.score = bucket.corner_truth
                         ? score_frame(timed.detections, truth, unsearched, options.tolerance_px)
                         : score_printed_ids(timed.detections, printed);
      result.found = std::move(timed.detections);
      cells[m].frames.push_back(std::move(result));
    }
  }
  return cells;
}

}  // namespace waymark::bench
