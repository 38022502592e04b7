#pragma once
// The pinhole camera with OpenCV's radial/tangential distortion model (k1..k6, p1, p2), in
// OpenCV's conventions: camera frame x right, y down, z forward; pixel (0,0) is the centre of
// the top-left pixel. A Camera with all coefficients zero is an ideal pinhole.

#include <array>
#include <optional>

#include <Eigen/Core>
#include <Eigen/LU>
#include <opencv2/core/mat.hpp>

namespace waymark {

// OpenCV's order of the coefficients in `distortion_coefficients`: k1 k2 p1 p2 k3 k4 k5 k6.
struct Distortion {
  double k1 = 0, k2 = 0, p1 = 0, p2 = 0, k3 = 0, k4 = 0, k5 = 0, k6 = 0;

  bool is_zero() const;
  std::array<double, 8> opencv_order() const { return {k1, k2, p1, p2, k3, k4, k5, k6}; }
};

// The distortion formula, once: undistorted normalised (x, y) = (X/Z, Y/Z) -> distorted
// normalised coordinates. Templated so that automatic differentiation (Ceres' Jets, in
// maps/internal/) runs through the same formula as Camera::distort_normalized.
template <typename T>
std::array<T, 2> distort_normalized_point(const Distortion& d, const T& x, const T& y) {
  const T r2 = x * x + y * y;
  const T r4 = r2 * r2;
  const T r6 = r4 * r2;
  const T radial =
      (1.0 + d.k1 * r2 + d.k2 * r4 + d.k3 * r6) / (1.0 + d.k4 * r2 + d.k5 * r4 + d.k6 * r6);
  return {x * radial + 2.0 * d.p1 * x * y + d.p2 * (r2 + 2.0 * x * x),
          y * radial + d.p1 * (r2 + 2.0 * y * y) + 2.0 * d.p2 * x * y};
}

class Camera {
 public:
  // Widest or tallest image a camera may have: beyond any sensor, and five times a 4K frame's
  // width, which the renderer's fine pass (Scene::downscale_factor) uses.
  static constexpr int kMaxImageSidePx = 32768;

  Camera() = default;
  // Checks the values (focal lengths > 0, size 1..kMaxImageSidePx, a rational denominator that
  // cannot vanish near the image) and throws InvalidArgument naming the bad one.
  Camera(double fx_px, double fy_px, double cx_px, double cy_px, int width_px, int height_px,
         const Distortion& distortion = {});
  // A distortion-free camera with the given horizontal field of view, centred principal point.
  static Camera from_horizontal_fov_deg(double fov_deg, int width_px, int height_px);
  // From OpenCV's 3x3 camera matrix and a 4, 5, 8 (or more, extra ignored if zero) element
  // distortion vector, as cv::calibrateCamera returns them.
  static Camera from_opencv(const cv::Mat& camera_matrix, const cv::Mat& distortion_coefficients,
                            int width_px, int height_px);

  double fx_px() const { return fx_; }
  double fy_px() const { return fy_; }
  double cx_px() const { return cx_; }
  double cy_px() const { return cy_; }
  int width_px() const { return width_; }
  int height_px() const { return height_; }
  const Distortion& distortion() const { return distortion_; }

  cv::Mat camera_matrix() const;            // 3x3 CV_64F
  cv::Mat distortion_coefficients() const;  // 1x8 CV_64F in OpenCV order (1x5 if k4..k6 = 0)

  // Point in the camera frame -> pixel. Points at or behind the camera (z <= 0) give nullopt.
  std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& point_in_camera) const;
  // Normalised image coordinates (x/z, y/z) -> pixel, with distortion.
  Eigen::Vector2d distort_normalized(const Eigen::Vector2d& normalized) const;
  // Pixel -> undistorted normalised coordinates (x/z, y/z); iterative inverse of the
  // distortion, accurate to ~1e-10 inside the image.
  Eigen::Vector2d undistort_to_normalized(const Eigen::Vector2d& pixel) const;
  // Unit-length ray through a pixel, in the camera frame.
  Eigen::Vector3d ray(const Eigen::Vector2d& pixel) const;

  // A camera for images resized by `scale` (0.5 = half size), as a pipeline that downsamples
  // its frames needs.
  Camera scaled(double scale) const;

 private:
  double fx_ = 1, fy_ = 1, cx_ = 0, cy_ = 0;
  int width_ = 0, height_ = 0;
  Distortion distortion_;
};

}  // namespace waymark
