// waymark's own checkerboard detector, with its default options. The timed call includes
// wrapping the frame in a GrayImageView (free: no copy).

#include <memory>

#include <waymark/boards/checkerboard_detector.h>
#include <waymark/core/image_view.h>

#include "method.h"

namespace waymark::bench {

Method waymark_method() {
  Method method;
  method.name = "waymark";
  method.settings = "waymark::CheckerboardDetector(grid, default CheckerboardDetectorOptions)";
  method.for_grid = [](const CheckerboardGrid& grid) -> std::optional<DetectFn> {
    // Shared, so the std::function stays copyable; detect() is const and reentrant.
    auto detector = std::make_shared<const CheckerboardDetector>(grid);
    return DetectFn([detector](const cv::Mat& gray) -> std::optional<Corners> {
      std::optional<CheckerboardDetection> detection = detector->detect(view_of(gray));
      if (!detection) return std::nullopt;
      return std::move(detection->corners_px);
    });
  };
  return method;
}

}  // namespace waymark::bench
