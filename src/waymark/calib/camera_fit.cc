#include <waymark/calib/camera_fit.h>

#include <cmath>
#include <numeric>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/version.hpp>

#include <waymark/calib/calibration_error.h>
#include <waymark/core/error.h>

namespace waymark {
namespace {

// The least points that fix a view's pose (a homography); has_enough_calibration_points() sets
// the stricter bound detectors use for partly visible boards.
constexpr int kMinPosePoints = 4;

std::vector<cv::Point3f> object_points(const CalibrationView& view) {
  std::vector<cv::Point3f> points;
  points.reserve(view.corners_in_board_m.size());
  for (const Eigen::Vector3d& p : view.corners_in_board_m) {
    points.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()),
                        static_cast<float>(p.z()));
  }
  return points;
}

std::vector<cv::Point2f> image_points(const CalibrationView& view) {
  std::vector<cv::Point2f> points;
  points.reserve(view.corners_px.size());
  for (const Eigen::Vector2d& p : view.corners_px) {
    points.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
  }
  return points;
}

// OpenCV before 4.7 estimated the residual variance as the sum of squared residuals over
// (points - parameters) rather than (2 x points - parameters), each point having two residuals
// (fixed in opencv/opencv pull request 22992, citing Hartley & Zisserman 2004, section 5.1.3).
// Every deviation it reported was about sqrt(2) too large; this factor undoes that.
double opencv_std_dev_correction(int points, int parameters) {
#if CV_VERSION_MAJOR < 4 || (CV_VERSION_MAJOR == 4 && CV_VERSION_MINOR < 7)
  if (points <= parameters) return 1.0;  // no redundancy: OpenCV's deviations are meaningless
  return std::sqrt(static_cast<double>(points - parameters) / (2 * points - parameters));
#else
  static_cast<void>(points);
  static_cast<void>(parameters);
  return 1.0;
#endif
}

IntrinsicsStdDev std_dev_from_opencv(const cv::Mat& s, double correction) {
  // OpenCV's order: fx fy cx cy k1 k2 p1 p2 k3 k4 k5 k6 s1..s4 tauX tauY.
  const auto at = [&](int i) {
    return i < static_cast<int>(s.total()) ? correction * s.at<double>(i) : 0.0;
  };
  IntrinsicsStdDev out;
  out.fx_px = at(0);
  out.fy_px = at(1);
  out.cx_px = at(2);
  out.cy_px = at(3);
  out.distortion = {at(4), at(5), at(6), at(7), at(8), at(9), at(10), at(11)};
  return out;
}

Eigen::Vector3d to_eigen(const cv::Mat& v) {
  return {v.at<double>(0), v.at<double>(1), v.at<double>(2)};
}

}  // namespace

CameraFit fit_camera(const std::vector<CalibrationView>& views,
                     const std::vector<int>& view_indices, int width_px, int height_px,
                     DistortionModel model) {
  std::vector<int> used = view_indices;
  if (used.empty()) {
    used.resize(views.size());
    std::iota(used.begin(), used.end(), 0);
  }
  std::vector<std::vector<cv::Point3f>> all_object_points;
  int points = 0;
  std::vector<std::vector<cv::Point2f>> all_image_points;
  for (const int i : used) {
    if (i < 0 || i >= static_cast<int>(views.size())) {
      throw InvalidArgument("view index " + std::to_string(i) + " is out of range (" +
                            std::to_string(views.size()) + " views)");
    }
    const CalibrationView& view = views[i];
    if (view.corners_px.size() != view.corners_in_board_m.size()) {
      throw InvalidArgument("view '" + view.source + "' has " +
                            std::to_string(view.corners_px.size()) + " corners in the image but " +
                            std::to_string(view.corners_in_board_m.size()) + " on the board");
    }
    if (static_cast<int>(view.corners_px.size()) < kMinPosePoints) {
      throw InvalidArgument("view '" + view.source + "' has " +
                            std::to_string(view.corners_px.size()) + " corners; a view needs " +
                            std::to_string(kMinPosePoints) + " or more to fix its pose");
    }
    points += static_cast<int>(view.corners_px.size());
    all_object_points.push_back(object_points(view));
    all_image_points.push_back(image_points(view));
  }

  cv::Mat camera_matrix, distortion, std_intrinsics, std_extrinsics, per_view_errors;
  std::vector<cv::Mat> rvecs, tvecs;
  double rms = 0;
  try {
    rms = cv::calibrateCamera(
        all_object_points, all_image_points, cv::Size(width_px, height_px), camera_matrix,
        distortion, rvecs, tvecs, std_intrinsics, std_extrinsics, per_view_errors,
        opencv_calibration_flags(model),
        cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 30, 1e-10));
  } catch (const cv::Exception& e) {
    throw CalibrationError("the calibration could not be solved from " +
                           std::to_string(used.size()) + " views (" + e.err +
                           "): use more views, tilted in different directions");
  }
  if (!std::isfinite(rms) || !cv::checkRange(camera_matrix) || !cv::checkRange(distortion)) {
    throw CalibrationError("the calibration diverged (non-finite result) on " +
                           std::to_string(used.size()) +
                           " views: use more views, tilted in different directions");
  }

  CameraFit fit;
  try {
    fit.camera = Camera::from_opencv(camera_matrix, distortion, width_px, height_px);
  } catch (const InvalidArgument& e) {
    throw CalibrationError(std::string("the calibration gave an invalid camera (") + e.what() +
                           "): use more views that cover the whole image, or a simpler --model");
  }
  fit.model = model;
  fit.rms_px = rms;
  const int parameters =
      static_cast<int>(estimated_parameter_names(model).size() + 6 * used.size());
  fit.std_dev = std_dev_from_opencv(std_intrinsics, opencv_std_dev_correction(points, parameters));
  for (std::size_t k = 0; k < used.size(); ++k) {
    ViewFit view;
    view.view_index = used[k];
    view.source = views[used[k]].source;
    view.rms_px = per_view_errors.at<double>(static_cast<int>(k));
    view.camera_from_board = Rigid3::from_rvec_tvec(to_eigen(rvecs[k]), to_eigen(tvecs[k]));
    fit.views.push_back(view);
  }
  return fit;
}

}  // namespace waymark
