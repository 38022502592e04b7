// The square-marker detector (detect/marker_detector.h) on arbitrary pixels. Header bytes: the
// family (an index into marker_family_names()), a byte of option bits, then the image's width,
// height and row padding (fuzz_image.h); the rest are the pixels. Detection must return without a
// sanitizer report, and each detection must be one the header promises: a configured family, an id
// in its range, finite corners, the bit errors within the bound.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>

#include <waymark/detect/marker_detector.h>
#include <waymark/markers/family.h>

#include "fuzz_check.h"
#include "fuzz_image.h"
#include "fuzz_input.h"

namespace {

waymark::MarkerDetectorOptions options_from(waymark::fuzz::FuzzInput& input) {
  const auto names = waymark::marker_family_names();
  waymark::MarkerDetectorOptions options;
  options.families = {std::string(names[input.byte() % names.size()])};
  const std::uint8_t bits = input.byte();
  options.decimation = 1 + (bits & 1);
  options.refine_corners = (bits & 2) == 0;
  options.refine_from_pattern = (bits & 4) == 0;
  options.adapt_to_noise = (bits & 8) == 0;
  options.cut_blob_necks = (bits & 16) != 0;
  return options;
}

// Building a detector costs up to tens of ms (its code lookups), far more than a detection on
// a small image, so each combination of family and options is built once. The lookups of a
// reversed-border family take up to 10 MiB, so the cache is emptied when it holds kMaxDetectors,
// which keeps a long run within the fuzzer's memory limit.
const waymark::MarkerDetector& detector_for(const waymark::MarkerDetectorOptions& options) {
  constexpr std::size_t kMaxDetectors = 64;
  static std::map<std::string, waymark::MarkerDetector> detectors;
  const std::string key =
      options.families.front() + "/" + std::to_string(options.decimation) +
      std::to_string(options.refine_corners) + std::to_string(options.refine_from_pattern) +
      std::to_string(options.adapt_to_noise) + std::to_string(options.cut_blob_necks);
  auto found = detectors.find(key);
  if (found == detectors.end()) {
    if (detectors.size() == kMaxDetectors) detectors.clear();
    found = detectors.emplace(key, options).first;
  }
  return found->second;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  waymark::fuzz::FuzzInput input(data, size);
  const waymark::MarkerDetectorOptions options = options_from(input);
  const waymark::MarkerDetector& detector = detector_for(options);
  const waymark::fuzz::FuzzImage image(input);
  for (const waymark::MarkerDetection& detection : detector.detect(image.view())) {
    waymark::fuzz::check(
        detection.family != nullptr && detection.family->name() == options.families.front(),
        "a detection is of the configured family");
    waymark::fuzz::check(detection.family->has_id(detection.id), "a detection's id is in range");
    waymark::fuzz::check(
        detection.hamming >= 0 && detection.hamming <= options.bit_errors_for(*detection.family),
        "a detection's bit errors are within the bound");
    for (const auto& corner : detection.corners_px) {
      waymark::fuzz::check(std::isfinite(corner.x()) && std::isfinite(corner.y()),
                           "a detection's corners are finite");
    }
  }
  return 0;
}
