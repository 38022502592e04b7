#include <waymark/calib/outlier_rejection.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include <waymark/core/error.h>
#include <waymark/core/statistics.h>

namespace waymark {

void OutlierRejectionOptions::validate() const {
  if (!(median_factor > 1) || !std::isfinite(median_factor)) {
    throw InvalidArgument("outlier median_factor must be a number above 1, got " +
                          std::to_string(median_factor));
  }
  if (!(min_rms_px >= 0) || !std::isfinite(min_rms_px)) {
    throw InvalidArgument("outlier min_rms_px must be >= 0 pixels, got " +
                          std::to_string(min_rms_px));
  }
  if (max_rounds < 1) {
    throw InvalidArgument("outlier max_rounds must be >= 1, got " + std::to_string(max_rounds));
  }
}

std::vector<RejectedView> find_outlier_views(const CameraFit& fit,
                                             const OutlierRejectionOptions& options) {
  std::vector<RejectedView> rejected;
  if (!options.enabled || fit.views.empty()) return rejected;
  std::vector<double> errors;
  for (const ViewFit& view : fit.views) errors.push_back(view.rms_px);
  const double median_rms_px = median(errors);
  const double limit = std::max(options.median_factor * median_rms_px, options.min_rms_px);
  for (const ViewFit& view : fit.views) {
    if (view.rms_px <= limit) continue;
    std::ostringstream reason;
    reason.precision(3);
    reason << "reprojection RMS " << view.rms_px << " px is above " << options.median_factor
           << " x the median view (" << median_rms_px << " px) and above " << options.min_rms_px
           << " px: the corners were likely misdetected, or the board moved or was blurred";
    rejected.push_back({view.view_index, view.source, view.rms_px, reason.str()});
  }
  std::sort(rejected.begin(), rejected.end(),
            [](const RejectedView& a, const RejectedView& b) { return a.rms_px > b.rms_px; });
  return rejected;
}

}  // namespace waymark
