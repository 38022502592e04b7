#pragma once
// Test helper (not installed): runs the detector on seeded rendered views (sim/marker_views.h)
// and scores it against their exact ground truth, the same way in every detector test.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <waymark/detect/marker_detector.h>
#include <waymark/sim/marker_views.h>

namespace waymark::test {

// A detection counts when its family and id match a marker of the view (each marker at most
// once); every other detection is a false positive.
struct Score {
  int markers = 0;
  int found = 0;
  int false_positives = 0;
  int off_by_more_than_1px = 0;
  double squared_error_sum = 0;
  int corners = 0;

  double recall() const { return markers ? static_cast<double>(found) / markers : 0; }
  double rmse_px() const { return corners ? std::sqrt(squared_error_sum / corners) : 0; }

  // Scores of several seeds summed, so that a bound does not rest on one seed's draw.
  Score& operator+=(const Score& other) {
    markers += other.markers;
    found += other.found;
    false_positives += other.false_positives;
    off_by_more_than_1px += other.off_by_more_than_1px;
    squared_error_sum += other.squared_error_sum;
    corners += other.corners;
    return *this;
  }
};

inline Score score_views(const MarkerViewSpec& spec, int views, std::uint64_t seed,
                         const MarkerDetectorOptions& options = {}) {
  MarkerDetectorOptions opts = options;
  opts.families = spec.families;
  const MarkerDetector detector(opts);
  Score score;
  for (int v = 0; v < views; ++v) {
    const MarkerView view = random_marker_view(spec, seed + static_cast<std::uint64_t>(v));
    const std::vector<MarkerDetection> detections = detector.detect(view_of(view.rendered.gray));
    std::vector<bool> matched(detections.size(), false);
    for (const MarkerTruth& truth : view.markers) {
      ++score.markers;
      for (std::size_t i = 0; i < detections.size(); ++i) {
        const MarkerDetection& d = detections[i];
        if (matched[i] || d.family != truth.family || d.id != truth.id) continue;
        matched[i] = true;
        ++score.found;
        double worst = 0;
        for (int k = 0; k < 4; ++k) {
          const double e = (d.corners_px[k] - truth.corners_px[k]).norm();
          worst = std::max(worst, e);
          score.squared_error_sum += e * e;
          ++score.corners;
        }
        if (worst > 1.0) ++score.off_by_more_than_1px;
        break;
      }
    }
    for (bool m : matched) score.false_positives += m ? 0 : 1;
  }
  return score;
}

}  // namespace waymark::test
