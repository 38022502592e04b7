#pragma once
// The whole calibration from frames: detect the target in each (calib/view_detection.h),
// calibrate (calib/calibration.h), then measure coverage and derive advice.

#include <string>
#include <vector>

#include <waymark/calib/calibration.h>
#include <waymark/calib/calibration_target.h>
#include <waymark/calib/coverage.h>
#include <waymark/calib/view_detection.h>
#include <waymark/io/frame_source.h>

namespace waymark {

struct ImageCalibrationOptions {
  ViewDetectorOptions detector;
  CalibrationOptions calibration;
  // Cells across the coverage grid (calib/coverage.h). More cells judge coverage more finely
  // and need more views to fill. >= 1, default 8.
  int coverage_cells_across = 8;
  // Stop reading frames once this many usable views are found (detect_views);
  // needed for a camera, whose frames never end. 0, the default, reads every frame.
  int max_views = 0;

  // Throws InvalidArgument naming the bad field.
  void validate() const;
};

struct ImageCalibration {
  DetectedViews detected;
  CalibrationResult calibration;
  CoverageMap coverage;  // of the views the calibration kept
  std::vector<std::string> advice;
};

// Throws what detect_views() and calibrate() throw; `progress` may be empty.
ImageCalibration calibrate_images(FrameSource& source, const CalibrationTarget& target,
                                  const ImageCalibrationOptions& options,
                                  const DetectionProgressCallback& progress);

// The calibration, coverage and advice of views already detected (what calibrate_images()
// does after detection).
ImageCalibration calibrate_detected_views(DetectedViews detected,
                                          const ImageCalibrationOptions& options);

}  // namespace waymark
