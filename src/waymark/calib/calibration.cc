#include <waymark/calib/calibration.h>

#include <algorithm>
#include <numeric>

#include <waymark/calib/calibration_error.h>
#include <waymark/core/error.h>

namespace waymark {

void CalibrationOptions::validate() const {
  if (min_views < 3) {
    throw InvalidArgument(
        "min_views must be >= 3 (a planar target needs three views to fix the "
        "intrinsics), got " +
        std::to_string(min_views));
  }
  outliers.validate();
}

CalibrationResult calibrate(const std::vector<CalibrationView>& views, int width_px, int height_px,
                            const CalibrationOptions& options) {
  options.validate();
  if (width_px <= 0 || height_px <= 0) {
    throw InvalidArgument("image size must be positive, got " + std::to_string(width_px) + "x" +
                          std::to_string(height_px));
  }
  if (static_cast<int>(views.size()) < options.min_views) {
    throw CalibrationError("calibration needs at least " + std::to_string(options.min_views) +
                           " views of the board, got " + std::to_string(views.size()) +
                           ": take 15 to 25 views, tilted and spread over the whole image");
  }
  std::vector<int> kept(views.size());
  std::iota(kept.begin(), kept.end(), 0);

  CalibrationResult result;
  result.views_given = static_cast<int>(views.size());
  result.fit = fit_camera(views, kept, width_px, height_px, options.model);
  for (int round = 0; round < options.outliers.max_rounds; ++round) {
    const std::vector<RejectedView> outliers = find_outlier_views(result.fit, options.outliers);
    if (outliers.empty()) break;
    if (static_cast<int>(kept.size() - outliers.size()) < options.min_views) break;
    for (const RejectedView& outlier : outliers) {
      kept.erase(std::find(kept.begin(), kept.end(), outlier.view_index));
      result.rejected.push_back(outlier);
    }
    result.fit = fit_camera(views, kept, width_px, height_px, options.model);
  }
  return result;
}

}  // namespace waymark
