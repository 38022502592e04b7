#include "scoring.h"

#include <algorithm>
#include <limits>

namespace waymark::bench {

FrameScore score_frame(const std::vector<Detection>& detections,
                       const std::vector<TruthMarker>& truth, double tolerance_px) {
  FrameScore score;
  score.markers = static_cast<int>(truth.size());
  score.found.assign(truth.size(), false);
  for (const Detection& d : detections) {
    // The closest unmatched marker of the same family and id, by its worst corner.
    int best = -1;
    double best_worst = std::numeric_limits<double>::infinity();
    for (std::size_t t = 0; t < truth.size(); ++t) {
      if (score.found[t] || truth[t].family != d.family || truth[t].id != d.id) continue;
      double worst = 0;
      for (int k = 0; k < 4; ++k) {
        worst = std::max(worst, (d.corners_px[k] - truth[t].corners_px[k]).norm());
      }
      if (worst < best_worst) {
        best_worst = worst;
        best = static_cast<int>(t);
      }
    }
    if (best < 0 || !(best_worst <= tolerance_px)) {
      ++score.false_positives;
      continue;
    }
    score.found[static_cast<std::size_t>(best)] = true;
    ++score.correct;
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector2d offset =
          d.corners_px[k] - truth[static_cast<std::size_t>(best)].corners_px[k];
      score.corner_errors_px.push_back(offset.norm());
      score.offset_sum_px += offset;
    }
  }
  return score;
}

FrameScore score_printed_ids(const std::vector<Detection>& detections,
                             const std::vector<PhotoMarker>& printed) {
  FrameScore score;
  score.markers = static_cast<int>(printed.size());
  score.found.assign(printed.size(), false);
  for (const Detection& d : detections) {
    bool matched = false;
    for (std::size_t i = 0; i < printed.size() && !matched; ++i) {
      if (!score.found[i] && printed[i].family == d.family && printed[i].id == d.id) {
        score.found[i] = true;
        matched = true;
      }
    }
    if (matched) {
      ++score.correct;
    } else {
      ++score.false_positives;
    }
  }
  return score;
}

}  // namespace waymark::bench
