#pragma once
// Matches a method's detections with the ground truth of one frame. Honest by construction: a
// detection counts only with the right family and id and all four corners, in waymark's order
// (TL, TR, BR, BL as printed), within the tolerance of the true ones; every other detection is
// a false positive (no marker there, a wrong id, wrong corners, the same marker twice, or a
// marker of a family that was not searched read as one that was).

#include <vector>

#include <Eigen/Core>

#include "frame_set.h"
#include "marker_method.h"

namespace waymark::bench {

struct FrameScore {
  int markers = 0;          // markers in the frame of the searched families
  int correct = 0;          // markers found with the right family, id and corners
  int false_positives = 0;  // detections that are not correct
  // Markers in view of families that were not searched, and the false positives whose centre
  // lies on one of them (a searched family's id read from another family's marker).
  int unsearched_markers = 0;
  int false_positives_on_unsearched = 0;
  // For every corner of every correct detection: distance to the truth (px) and signed offset
  // (detected - truth), which would reveal a different pixel convention.
  std::vector<double> corner_errors_px;
  Eigen::Vector2d offset_sum_px = Eigen::Vector2d::Zero();
  // Per marker in the frame's order: found correctly.
  std::vector<bool> found;
};

// `truth`: the markers of the searched families, which detections are matched with;
// `unsearched`: the other markers in view, which no detection may match.
FrameScore score_frame(const std::vector<Detection>& detections,
                       const std::vector<TruthMarker>& truth,
                       const std::vector<TruthMarker>& unsearched, double tolerance_px);

// A photo without corner truth: a detection of a printed marker (family and id) is correct the
// first time, every other detection (an id not printed there, or one found twice) is a false
// positive. `markers` is the number printed; corner errors stay empty.
FrameScore score_printed_ids(const std::vector<Detection>& detections,
                             const std::vector<PhotoMarker>& printed);

}  // namespace waymark::bench
