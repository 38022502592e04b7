#include "scoring.h"

#include <algorithm>
#include <limits>

namespace waymark::bench {
namespace {

// Whether `point` lies inside the convex quad (either orientation).
bool inside(const Quad& quad, const Eigen::Vector2d& point) {
  int sign = 0;
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d edge = quad[(k + 1) % 4] - quad[k];
    const Eigen::Vector2d to_point = point - quad[k];
    const double cross = edge.x() * to_point.y() - edge.y() * to_point.x();
    const int s = cross > 0 ? 1 : (cross < 0 ? -1 : 0);
    if (s != 0 && sign != 0 && s != sign) return false;
    if (s != 0) sign = s;
  }
  return true;
}

bool on_unsearched(const Detection& d, const std::vector<TruthMarker>& unsearched) {
  const Eigen::Vector2d centre =
      0.25 * (d.corners_px[0] + d.corners_px[1] + d.corners_px[2] + d.corners_px[3]);
  return std::any_of(unsearched.begin(), unsearched.end(),
                     [&](const TruthMarker& m) { return inside(m.corners_px, centre); });
}

}  // namespace

FrameScore score_frame(const std::vector<Detection>& detections,
                       const std::vector<TruthMarker>& truth,
                       const std::vector<TruthMarker>& unsearched, double tolerance_px) {
  FrameScore score;
  score.markers = static_cast<int>(truth.size());
  score.unsearched_markers = static_cast<int>(unsearched.size());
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
      if (on_unsearched(d, unsearched)) ++score.false_positives_on_unsearched;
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
