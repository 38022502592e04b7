#include <waymark/calib/calibrate_images.h>

#include <utility>

#include <waymark/calib/advice.h>
#include <waymark/core/error.h>

namespace waymark {

void ImageCalibrationOptions::validate() const {
  detector.validate();
  calibration.validate();
  if (coverage_cells_across < 1) {
    throw InvalidArgument("coverage_cells_across must be >= 1, got " +
                          std::to_string(coverage_cells_across));
  }
  if (max_views < 0) {
    throw InvalidArgument("max_views must be >= 0 (0: every frame), got " +
                          std::to_string(max_views));
  }
}

ImageCalibration calibrate_detected_views(DetectedViews detected,
                                          const ImageCalibrationOptions& options) {
  options.validate();
  CalibrationResult calibration =
      calibrate(detected.views, detected.width_px, detected.height_px, options.calibration);
  std::vector<CalibrationView> kept;
  for (const ViewFit& view : calibration.fit.views) kept.push_back(detected.views[view.view_index]);
  CoverageMap coverage(kept, detected.width_px, detected.height_px, options.coverage_cells_across);
  std::vector<std::string> advice = calibration_advice(calibration, detected.views, coverage);
  return {std::move(detected), std::move(calibration), std::move(coverage), std::move(advice)};
}

ImageCalibration calibrate_images(FrameSource& source, const CalibrationTarget& target,
                                  const ImageCalibrationOptions& options,
                                  const DetectionProgressCallback& progress) {
  options.validate();
  return calibrate_detected_views(
      detect_views(source, target, options.detector, progress, nullptr, options.max_views),
      options);
}

}  // namespace waymark
