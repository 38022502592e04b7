#pragma once
// Intrinsic calibration from views of a planar target: fit (calib/camera_fit.h), drop the
// outlier views (calib/outlier_rejection.h) and fit again without them.

#include <vector>

#include <waymark/calib/camera_fit.h>
#include <waymark/calib/distortion_model.h>
#include <waymark/calib/outlier_rejection.h>

namespace waymark {

struct CalibrationOptions {
  // The distortion coefficients to estimate. k1k2p1p2k3 suits most lenses; k1k2 when views
  // are few or the lens is narrow (fewer parameters, steadier); rational for wide-angle lenses
  // with many views that reach the image corners. Default k1k2p1p2k3.
  DistortionModel model = DistortionModel::kK1K2P1P2K3;
  // Fewest views a calibration is made from (after outlier rejection). Three is the least from
  // which a planar target determines the intrinsics (Zhang 2000); 15..25 varied views give a
  // good calibration. >= 3, default 3.
  int min_views = 3;
  OutlierRejectionOptions outliers;

  // Throws InvalidArgument naming the bad field.
  void validate() const;
};

struct CalibrationResult {
  // The final fit, on the views kept; fit.views[k].view_index names the input view.
  CameraFit fit;
  // Views dropped as outliers, in the order they were dropped, with the reason.
  std::vector<RejectedView> rejected;
  int views_given = 0;
};

// Calibrates a camera of width_px x height_px from `views` (calib/calibration_view.h). Outliers are
// dropped only while at least options.min_views views remain. Throws CalibrationError when fewer
// than options.min_views views are given or the fit fails, InvalidArgument for invalid options, a
// bad image size or a view fit_camera() refuses.
CalibrationResult calibrate(const std::vector<CalibrationView>& views, int width_px, int height_px,
                            const CalibrationOptions& options = {});

}  // namespace waymark
