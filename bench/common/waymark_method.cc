// waymark's own marker detector: every family of the set in one detector, one pass. The timed
// call includes wrapping the frame in a GrayImageView (free: no copy).

#include <memory>
#include <string>

#include <waymark/core/image_view.h>
#include <waymark/detect/marker_detector.h>

#include "marker_method.h"

namespace waymark::bench {

Method waymark_method(int decimation) {
  const bool default_knob = decimation == MarkerDetectorOptions().decimation;
  Method method;
  method.name = default_knob ? "waymark" : "waymark_d" + std::to_string(decimation);
  method.settings =
      "waymark::MarkerDetector, all families of the set in one detector, default "
      "MarkerDetectorOptions" +
      std::string(default_knob ? " (decimation " : " but decimation ") +
      std::to_string(decimation) + (default_knob ? ")" : "");
  method.reads = [](const std::string&) { return true; };
  method.for_families = [decimation](const std::vector<std::string>& families) {
    MarkerDetectorOptions options;
    options.families = families;
    options.decimation = decimation;
    // Shared, so the std::function stays copyable; detect() is const and reentrant.
    auto detector = std::make_shared<const MarkerDetector>(options);
    return DetectFn([detector](const cv::Mat& gray) {
      std::vector<Detection> out;
      for (const MarkerDetection& d : detector->detect(view_of(gray))) {
        out.push_back({std::string(d.family->name()), d.id, d.corners_px});
      }
      return out;
    });
  };
  return method;
}

}  // namespace waymark::bench
