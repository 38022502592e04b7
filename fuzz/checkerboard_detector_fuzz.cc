// The checkerboard detector (boards/checkerboard_detector.h) on arbitrary pixels. Header bytes:
// the grid's columns and rows of inner corners (2..9 each), the coarsest pyramid level (0..6,
// the whole documented range), a byte of option bits, then the
// image's width, height and row padding (fuzz_image.h); the rest are the pixels. Detection must
// return without a sanitizer report, and a board found must have every corner of the grid asked
// for, finite, with a quality in [0, 1].

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>

#include <waymark/boards/checkerboard_detector.h>

#include "fuzz_check.h"
#include "fuzz_image.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  waymark::fuzz::FuzzInput input(data, size);
  const waymark::CheckerboardGrid grid{input.in_range(2, 9), input.in_range(2, 9)};
  waymark::CheckerboardDetectorOptions options;
  options.coarsest_level = input.in_range(0, 6);
  const std::uint8_t bits = input.byte();
  options.search_full_resolution = (bits & 1) == 0;
  options.max_missing_corners = (bits >> 1) & 3;
  const waymark::CheckerboardDetector detector(grid, options);
  const waymark::fuzz::FuzzImage image(input);
  const std::optional<waymark::CheckerboardDetection> board = detector.detect(image.view());
  if (!board) return 0;
  waymark::fuzz::check(board->corners_px.size() == static_cast<std::size_t>(grid.corner_count()) &&
                           board->corner_quality.size() == board->corners_px.size(),
                       "a board has every corner of its grid");
  for (std::size_t i = 0; i < board->corners_px.size(); ++i) {
    const auto& corner = board->corners_px[i];
    waymark::fuzz::check(std::isfinite(corner.x()) && std::isfinite(corner.y()),
                         "a board's corners are finite");
    waymark::fuzz::check(board->corner_quality[i] >= 0 && board->corner_quality[i] <= 1,
                         "a corner's quality is in [0, 1]");
  }
  return 0;
}
