#include <waymark/calib/advice.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include <waymark/core/statistics.h>

namespace waymark {
namespace {

constexpr int kRecommendedViews = 10;
constexpr double kMinGoodTiltDeg = 25;
constexpr double kTiltedDeg = 15;  // a view counts as tilted about an axis above this
constexpr double kMinCoveredFraction = 0.6;
constexpr double kBlurFloorPx = 2.0;
constexpr double kBlurMedianFactor = 1.5;
constexpr double kHighRmsPx = 1.0;
constexpr double kMaxFocalRelativeStdDev = 0.005;
constexpr double kMaxPrincipalPointRelativeStdDev = 0.01;

std::string percent(double fraction) {
  std::ostringstream out;
  out.precision(2);
  out << 100 * fraction << " %";
  return out.str();
}

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + items[i];
  return out;
}

void advise_outliers(const CalibrationResult& result, std::vector<std::string>& advice) {
  if (result.rejected.empty()) return;
  std::vector<std::string> names;
  for (const RejectedView& view : result.rejected) names.push_back(view.source);
  advice.push_back(std::to_string(names.size()) +
                   (names.size() == 1 ? " view was" : " views were") + " dropped as outliers (" +
                   join(names) +
                   "): check that they show the whole board, sharp and flat, or retake them");
}

void advise_view_count(const CalibrationResult& result, std::vector<std::string>& advice) {
  const int kept = static_cast<int>(result.fit.views.size());
  if (kept >= kRecommendedViews) return;
  advice.push_back("take more views: only " + std::to_string(kept) +
                   " were used; 15 to 25 varied views give a steadier calibration");
}

void advise_tilt(const CalibrationResult& result, std::vector<std::string>& advice) {
  double max_tilt_deg = 0;
  bool tilted_left_right = false, tilted_up_down = false;
  for (const ViewFit& view : result.fit.views) {
    max_tilt_deg = std::max(max_tilt_deg, board_tilt_deg(view.camera_from_board));
    // The board normal in the camera frame: its x part is a turn left/right, its y part a tilt
    // up/down.
    const Eigen::Vector3d normal = view.camera_from_board.rotation_matrix().col(2);
    const double deg = 180 / std::numbers::pi;
    if (std::abs(std::asin(std::clamp(normal.x(), -1.0, 1.0))) * deg > kTiltedDeg) {
      tilted_left_right = true;
    }
    if (std::abs(std::asin(std::clamp(normal.y(), -1.0, 1.0))) * deg > kTiltedDeg) {
      tilted_up_down = true;
    }
  }
  if (max_tilt_deg < kMinGoodTiltDeg) {
    advice.push_back("tilt the board more: the most tilted view is only " +
                     std::to_string(std::lround(max_tilt_deg)) +
                     " degrees from facing the camera; add views turned 30 to 45 degrees left, "
                     "right, up and down (the focal length is poorly determined otherwise)");
  } else if (!tilted_left_right || !tilted_up_down) {
    advice.push_back(std::string("tilt the board in both directions: no view is turned ") +
                     (tilted_left_right ? "up or down" : "left or right") + " by more than " +
                     std::to_string(std::lround(kTiltedDeg)) + " degrees");
  }
}

void advise_coverage(const CoverageMap& coverage, std::vector<std::string>& advice) {
  const std::vector<std::string> empty = coverage.empty_image_corners();
  if (!empty.empty()) {
    advice.push_back("cover the image corners: no board corner reached the " + join(empty) +
                     (empty.size() == 1 ? " corner" : " corners") +
                     " of the image, where the lens distortion is largest");
  }
  if (coverage.covered_fraction() < kMinCoveredFraction) {
    advice.push_back("spread the views over the whole image: only " +
                     percent(coverage.covered_fraction()) +
                     " of it had board corners (see the coverage picture)");
  }
}

void advise_blur(const CalibrationResult& result, const std::vector<CalibrationView>& views,
                 std::vector<std::string>& advice) {
  std::vector<double> blurs;
  for (const ViewFit& fit : result.fit.views) {
    if (views[fit.view_index].blur_px >= 0) blurs.push_back(views[fit.view_index].blur_px);
  }
  if (blurs.empty()) return;
  const double limit = std::max(kBlurFloorPx, kBlurMedianFactor * upper_median(blurs));
  std::vector<std::string> blurred;
  for (const CalibrationView& view : views) {
    if (view.blur_px > limit) blurred.push_back(view.source);
  }
  if (blurred.empty()) return;
  advice.push_back((blurred.size() == 1
                        ? std::string("this view is")
                        : "these " + std::to_string(blurred.size()) + " views are") +
                   " blurred: " + join(blurred) +
                   "; hold the camera and board still, use more light or a shorter exposure, and "
                   "focus at the board's distance");
}

void advise_error(const CalibrationResult& result, std::vector<std::string>& advice) {
  if (result.fit.rms_px <= kHighRmsPx) return;
  std::ostringstream out;
  out.precision(3);
  out << "the reprojection error is high (" << result.fit.rms_px
      << " px RMS): check that the board is flat and rigid, that --target matches it, and "
         "that the images are not resized or stabilised";
  if (result.fit.model != DistortionModel::kRational) {
    out << "; a wide-angle lens may need --model rational";
  }
  advice.push_back(out.str());
}

void advise_uncertainty(const CalibrationResult& result, std::vector<std::string>& advice) {
  const Camera& camera = result.fit.camera;
  const IntrinsicsStdDev& s = result.fit.std_dev;
  const double focal = std::max(s.fx_px / camera.fx_px(), s.fy_px / camera.fy_px());
  const double centre = std::max(s.cx_px / camera.width_px(), s.cy_px / camera.height_px());
  if (focal > kMaxFocalRelativeStdDev) {
    advice.push_back("the focal length is uncertain (1 sigma " + percent(focal) +
                     "): add views with the board tilted 30 to 45 degrees");
  }
  if (centre > kMaxPrincipalPointRelativeStdDev) {
    advice.push_back("the principal point is uncertain (1 sigma " + percent(centre) +
                     " of the image size): add tilted views and views near the image edges");
  }
}

}  // namespace

double board_tilt_deg(const Rigid3& camera_from_board) {
  // The board's z axis points toward the viewer, so a board facing the camera has normal -z.
  const double cos_tilt = -camera_from_board.rotation_matrix()(2, 2);
  return std::acos(std::clamp(cos_tilt, -1.0, 1.0)) * 180 / std::numbers::pi;
}

std::vector<std::string> calibration_advice(const CalibrationResult& result,
                                            const std::vector<CalibrationView>& views,
                                            const CoverageMap& coverage) {
  std::vector<std::string> advice;
  advise_outliers(result, advice);
  advise_view_count(result, advice);
  advise_tilt(result, advice);
  advise_coverage(coverage, advice);
  advise_blur(result, views, advice);
  advise_error(result, advice);
  advise_uncertainty(result, advice);
  if (advice.empty()) {
    advice.push_back("the views look good: enough of them, tilted, sharp and covering the image");
  }
  return advice;
}

}  // namespace waymark
