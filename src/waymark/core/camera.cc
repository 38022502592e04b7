#include <waymark/core/camera.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <waymark/core/error.h>

namespace waymark {

bool Distortion::is_zero() const {
  for (double c : opencv_order()) {
    if (c != 0) return false;
  }
  return true;
}

Camera::Camera(double fx_px, double fy_px, double cx_px, double cy_px, int width_px, int height_px,
               const Distortion& distortion)
    : fx_(fx_px),
      fy_(fy_px),
      cx_(cx_px),
      cy_(cy_px),
      width_(width_px),
      height_(height_px),
      distortion_(distortion) {
  if (!(fx_ > 0) || !(fy_ > 0) || !std::isfinite(fx_) || !std::isfinite(fy_)) {
    throw InvalidArgument("camera focal lengths must be positive, got fx=" + std::to_string(fx_) +
                          " fy=" + std::to_string(fy_));
  }
  if (width_ <= 0 || height_ <= 0) {
    throw InvalidArgument("camera image size must be positive, got " + std::to_string(width_) +
                          "x" + std::to_string(height_));
  }
  if (width_ > kMaxImageSidePx || height_ > kMaxImageSidePx) {
    throw InvalidArgument("camera image size " + std::to_string(width_) + "x" +
                          std::to_string(height_) + " is larger than waymark handles (" +
                          std::to_string(kMaxImageSidePx) + " px a side)");
  }
  if (!std::isfinite(cx_) || !std::isfinite(cy_)) {
    throw InvalidArgument("camera principal point must be finite");
  }
  for (double c : distortion_.opencv_order()) {
    if (!std::isfinite(c)) throw InvalidArgument("camera distortion coefficients must be finite");
  }
}

Camera Camera::from_horizontal_fov_deg(double fov_deg, int width_px, int height_px) {
  if (!(fov_deg > 0 && fov_deg < 180)) {
    throw InvalidArgument("field of view must be between 0 and 180 degrees, got " +
                          std::to_string(fov_deg));
  }
  const double f = 0.5 * width_px / std::tan(0.5 * fov_deg * std::numbers::pi / 180.0);
  return Camera(f, f, 0.5 * (width_px - 1), 0.5 * (height_px - 1), width_px, height_px);
}

Camera Camera::from_opencv(const cv::Mat& camera_matrix, const cv::Mat& distortion_coefficients,
                           int width_px, int height_px) {
  if (camera_matrix.rows != 3 || camera_matrix.cols != 3) {
    throw InvalidArgument("camera_matrix must be 3x3, got " + std::to_string(camera_matrix.rows) +
                          "x" + std::to_string(camera_matrix.cols));
  }
  cv::Mat k;
  camera_matrix.convertTo(k, CV_64F);
  if (std::abs(k.at<double>(0, 1)) > 1e-9 || std::abs(k.at<double>(1, 0)) > 1e-9 ||
      std::abs(k.at<double>(2, 0)) > 1e-9 || std::abs(k.at<double>(2, 1)) > 1e-9 ||
      std::abs(k.at<double>(2, 2) - 1) > 1e-9) {
    throw InvalidArgument(
        "camera_matrix must be [fx 0 cx; 0 fy cy; 0 0 1] (no skew); this one is not");
  }
  Distortion d;
  if (!distortion_coefficients.empty()) {
    cv::Mat dist;
    distortion_coefficients.reshape(1, 1).convertTo(dist, CV_64F);
    const int n = dist.cols;
    if (n != 4 && n != 5 && n != 8 && n != 12 && n != 14) {
      throw InvalidArgument("distortion_coefficients must have 4, 5, 8, 12 or 14 elements, got " +
                            std::to_string(n));
    }
    double* slots[8] = {&d.k1, &d.k2, &d.p1, &d.p2, &d.k3, &d.k4, &d.k5, &d.k6};
    for (int i = 0; i < std::min(n, 8); ++i) *slots[i] = dist.at<double>(0, i);
    for (int i = 8; i < n; ++i) {
      if (dist.at<double>(0, i) != 0) {
        throw InvalidArgument(
            "thin-prism and tilt distortion terms (s1..s4, tauX, tauY) are not supported; "
            "recalibrate with k1..k6, p1, p2 only");
      }
    }
  }
  return Camera(k.at<double>(0, 0), k.at<double>(1, 1), k.at<double>(0, 2), k.at<double>(1, 2),
                width_px, height_px, d);
}

cv::Mat Camera::camera_matrix() const {
  return (cv::Mat_<double>(3, 3) << fx_, 0, cx_, 0, fy_, cy_, 0, 0, 1);
}

cv::Mat Camera::distortion_coefficients() const {
  const auto& d = distortion_;
  if (d.k4 == 0 && d.k5 == 0 && d.k6 == 0) {
    return (cv::Mat_<double>(1, 5) << d.k1, d.k2, d.p1, d.p2, d.k3);
  }
  return (cv::Mat_<double>(1, 8) << d.k1, d.k2, d.p1, d.p2, d.k3, d.k4, d.k5, d.k6);
}

std::optional<Eigen::Vector2d> Camera::project(const Eigen::Vector3d& point_in_camera) const {
  if (!(point_in_camera.z() > 0)) return std::nullopt;
  return distort_normalized(point_in_camera.head<2>() / point_in_camera.z());
}

Eigen::Vector2d Camera::distort_normalized(const Eigen::Vector2d& normalized) const {
  const std::array<double, 2> distorted =
      distort_normalized_point(distortion_, normalized.x(), normalized.y());
  return {fx_ * distorted[0] + cx_, fy_ * distorted[1] + cy_};
}

Eigen::Vector2d Camera::undistort_to_normalized(const Eigen::Vector2d& pixel) const {
  const Eigen::Vector2d distorted((pixel.x() - cx_) / fx_, (pixel.y() - cy_) / fy_);
  if (distortion_.is_zero()) return distorted;
  // Gauss-Newton on distort(p) = pixel with a numeric Jacobian: converges in a few steps for
  // any lens a calibration produces, where OpenCV's fixed-point iteration can stall at strong
  // distortion near the image corners.
  Eigen::Vector2d p = distorted;
  const Eigen::Vector2d target(pixel);
  for (int iter = 0; iter < 20; ++iter) {
    const Eigen::Vector2d residual = distort_normalized(p) - target;
    if (residual.squaredNorm() < 1e-24) break;
    constexpr double h = 1e-7;
    Eigen::Matrix2d jacobian;
    jacobian.col(0) = (distort_normalized(p + Eigen::Vector2d(h, 0)) - distort_normalized(p)) / h;
    jacobian.col(1) = (distort_normalized(p + Eigen::Vector2d(0, h)) - distort_normalized(p)) / h;
    p -= jacobian.partialPivLu().solve(residual);
  }
  return p;
}

Eigen::Vector3d Camera::ray(const Eigen::Vector2d& pixel) const {
  const Eigen::Vector2d n = undistort_to_normalized(pixel);
  return Eigen::Vector3d(n.x(), n.y(), 1.0).normalized();
}

Camera Camera::scaled(double scale) const {
  if (!(scale > 0)) throw InvalidArgument("camera scale must be positive");
  // Pixel centres sit at integers, so the principal point scales about -0.5.
  return Camera(fx_ * scale, fy_ * scale, (cx_ + 0.5) * scale - 0.5, (cy_ + 0.5) * scale - 0.5,
                static_cast<int>(std::lround(width_ * scale)),
                static_cast<int>(std::lround(height_ * scale)), distortion_);
}

}  // namespace waymark
