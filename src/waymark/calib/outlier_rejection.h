#pragma once
// Which views of a calibration to drop as outliers: a view whose reprojection error stands far
// above the others' is usually a misdetected board, a board that moved during the exposure or
// a badly blurred image, and it pulls the whole fit toward itself.

#include <string>
#include <vector>

#include <waymark/calib/camera_fit.h>

namespace waymark {

struct OutlierRejectionOptions {
  // Drop outlier views and fit again. Turn off to see every view's error in the fit, e.g. when
  // studying why a view is bad. Default on.
  bool enabled = true;
  // A view is an outlier when its RMS exceeds median_factor x the median view RMS ...
  // Lower it to be stricter with a good set of views. > 1, default 3.
  double median_factor = 3.0;
  // ... and also exceeds this floor, pixels, so that a set of excellent views (all near
  // 0.1 px) does not lose views for errors nobody would notice. >= 0, default 1.
  double min_rms_px = 1.0;
  // Rounds of drop-and-refit; each refit may reveal views the previous fit hid. >= 1,
  // default 3.
  int max_rounds = 3;

  // Throws InvalidArgument naming the bad field.
  void validate() const;
};

struct RejectedView {
  int view_index = 0;  // index into the views given to the calibration
  std::string source;
  double rms_px = 0;   // the view's RMS in the fit that rejected it
  std::string reason;  // a sentence for the report
};

// The views of `fit` that are outliers by the rule above, worst first; empty when rejection is
// disabled.
std::vector<RejectedView> find_outlier_views(const CameraFit& fit,
                                             const OutlierRejectionOptions& options);

}  // namespace waymark
