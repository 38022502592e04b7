#include <waymark/io/overlay.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include <opencv2/imgproc.hpp>

#include <waymark/core/error.h>

namespace waymark {
namespace {

// OpenCV's drawing functions take fixed-point coordinates with this many fractional bits.
constexpr int kShift = 4;
constexpr double kScale = 1 << kShift;
// Far enough outside any image to be meaningless, small enough that fixed point cannot
// overflow an int.
constexpr double kMaxCoordinatePx = 1e5;
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

void check_image(const cv::Mat& image) {
  if (image.empty() || image.type() != CV_8UC3) {
    throw InvalidArgument("overlay drawing needs a non-empty 8-bit BGR image (CV_8UC3), got " +
                          std::to_string(image.cols) + "x" + std::to_string(image.rows) +
                          " of OpenCV type " + std::to_string(image.type()));
  }
}

std::optional<cv::Point> fixed_point(const Eigen::Vector2d& p) {
  if (!p.allFinite() || std::abs(p.x()) > kMaxCoordinatePx || std::abs(p.y()) > kMaxCoordinatePx) {
    return std::nullopt;
  }
  return cv::Point(static_cast<int>(std::lround(p.x() * kScale)),
                   static_cast<int>(std::lround(p.y() * kScale)));
}

void put_label(cv::Mat& image, const std::string& text, const Eigen::Vector2d& anchor_px,
               double offset_px, double font_scale, int thickness_px, const cv::Scalar& colour) {
  const cv::Point at(static_cast<int>(std::lround(anchor_px.x() + offset_px)),
                     static_cast<int>(std::lround(anchor_px.y() - offset_px)));
  cv::putText(image, text, at, kFont, font_scale, colour, thickness_px, cv::LINE_AA);
}

// The part of the segment from `a` to `b` (camera frame) that lies in front of the camera and
// inside the cone where the lens model holds, as the fractions [t0, t1] along it. That part
// is one interval because the region is convex.
class ViewCone {
 public:
  explicit ViewCone(const Camera& camera) {
    const double w = camera.width_px() - 1.0, h = camera.height_px() - 1.0;
    double corner_radius = 0;
    for (const Eigen::Vector2d& corner : {Eigen::Vector2d(0, 0), Eigen::Vector2d(w, 0),
                                          Eigen::Vector2d(0, h), Eigen::Vector2d(w, h)}) {
      corner_radius = std::max(corner_radius, camera.undistort_to_normalized(corner).norm());
    }
    max_radius_ = 1.25 * corner_radius;
  }

  bool contains(const Eigen::Vector3d& p) const {
    return p.z() > 0 && p.head<2>().norm() <= max_radius_ * p.z();
  }

  std::optional<std::array<double, 2>> clip(const Eigen::Vector3d& a,
                                            const Eigen::Vector3d& b) const {
    constexpr int kSamples = 64;
    int first = -1, last = -1;
    for (int i = 0; i <= kSamples; ++i) {
      if (contains(at(a, b, static_cast<double>(i) / kSamples))) {
        if (first < 0) first = i;
        last = i;
      }
    }
    if (first < 0) return std::nullopt;
    const double t0 = first == 0 ? 0.0
                                 : boundary(a, b, (first - 1.0) / kSamples,
                                            static_cast<double>(first) / kSamples);
    const double t1 = last == kSamples ? 1.0
                                       : boundary(a, b, (last + 1.0) / kSamples,
                                                  static_cast<double>(last) / kSamples);
    return std::array<double, 2>{t0, t1};
  }

 private:
  static Eigen::Vector3d at(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t) {
    return a + t * (b - a);
  }

  // Bisects between a fraction outside the cone and one inside; returns the inside end.
  double boundary(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double outside,
                  double inside) const {
    for (int i = 0; i < 30; ++i) {
      const double middle = 0.5 * (outside + inside);
      (contains(at(a, b, middle)) ? inside : outside) = middle;
    }
    return inside;
  }

  double max_radius_ = 0;
};

void draw_projected_segment(cv::Mat& image, const Camera& camera, const ViewCone& cone,
                            const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                            const cv::Scalar& colour) {
  const std::optional<std::array<double, 2>> interval = cone.clip(a, b);
  if (!interval) return;
  // Enough pieces that a distorted axis looks curved, as the lens makes it.
  constexpr int kPieces = 16;
  std::vector<cv::Point> polyline;
  for (int i = 0; i <= kPieces; ++i) {
    const double t = (*interval)[0] + ((*interval)[1] - (*interval)[0]) * i / kPieces;
    const Eigen::Vector3d p = a + t * (b - a);
    if (const auto point = fixed_point(camera.distort_normalized(p.head<2>() / p.z()))) {
      polyline.push_back(*point);
    }
  }
  if (polyline.size() < 2) return;
  cv::polylines(image, polyline, false, colour, 2, cv::LINE_AA, kShift);
}

}  // namespace

void NumberedPointsOptions::validate() const {
  if (!(radius_px > 0) || !std::isfinite(radius_px)) {
    throw InvalidArgument("numbered points option 'radius_px' must be > 0, got " +
                          std::to_string(radius_px));
  }
  if (thickness_px < 1) {
    throw InvalidArgument("numbered points option 'thickness_px' must be >= 1, got " +
                          std::to_string(thickness_px));
  }
  if (!(font_scale > 0) || !std::isfinite(font_scale)) {
    throw InvalidArgument("numbered points option 'font_scale' must be > 0, got " +
                          std::to_string(font_scale));
  }
}

void draw_numbered_points(cv::Mat& image, const std::vector<Eigen::Vector2d>& points_px,
                          const NumberedPointsOptions& options) {
  check_image(image);
  options.validate();
  const int radius = static_cast<int>(std::lround(options.radius_px * kScale));
  for (std::size_t i = 0; i < points_px.size(); ++i) {
    const std::optional<cv::Point> centre = fixed_point(points_px[i]);
    if (!centre) continue;
    cv::circle(image, *centre, radius, options.colour_bgr, options.thickness_px, cv::LINE_AA,
               kShift);
    if (options.draw_indices) {
      put_label(image, std::to_string(i), points_px[i], options.radius_px + 2, options.font_scale,
                options.thickness_px, options.colour_bgr);
    }
  }
}

void draw_axes(cv::Mat& image, const Camera& camera, const Rigid3& camera_from_target,
               double axis_length_m) {
  check_image(image);
  if (!(axis_length_m > 0) || !std::isfinite(axis_length_m)) {
    throw InvalidArgument("axis length must be a positive number of metres, got " +
                          std::to_string(axis_length_m));
  }
  const ViewCone cone(camera);
  const Eigen::Vector3d origin_in_camera = camera_from_target * Eigen::Vector3d::Zero();
  const std::array<cv::Scalar, 3> colours = {cv::Scalar(0, 0, 255), cv::Scalar(0, 255, 0),
                                             cv::Scalar(255, 0, 0)};
  for (int axis = 0; axis < 3; ++axis) {
    const Eigen::Vector3d tip_in_camera =
        camera_from_target * Eigen::Vector3d(axis_length_m * Eigen::Vector3d::Unit(axis));
    draw_projected_segment(image, camera, cone, origin_in_camera, tip_in_camera, colours[axis]);
  }
}

void draw_cube(cv::Mat& image, const Camera& camera, const Rigid3& camera_from_target,
               double side_m, const cv::Scalar& colour_bgr) {
  check_image(image);
  if (!(side_m > 0) || !std::isfinite(side_m)) {
    throw InvalidArgument("cube side must be a positive number of metres, got " +
                          std::to_string(side_m));
  }
  const ViewCone cone(camera);
  const double h = 0.5 * side_m;
  // Base corners 0..3 and top corners 4..7, each top above its base corner.
  std::array<Eigen::Vector3d, 8> corners_in_camera;
  const std::array<Eigen::Vector2d, 4> square = {Eigen::Vector2d(-h, h), Eigen::Vector2d(h, h),
                                                 Eigen::Vector2d(h, -h), Eigen::Vector2d(-h, -h)};
  for (int i = 0; i < 4; ++i) {
    corners_in_camera[i] = camera_from_target * Eigen::Vector3d(square[i].x(), square[i].y(), 0);
    corners_in_camera[i + 4] =
        camera_from_target * Eigen::Vector3d(square[i].x(), square[i].y(), side_m);
  }
  for (int i = 0; i < 4; ++i) {
    const int next = (i + 1) % 4;
    draw_projected_segment(image, camera, cone, corners_in_camera[i], corners_in_camera[next],
                           colour_bgr);
    draw_projected_segment(image, camera, cone, corners_in_camera[i + 4],
                           corners_in_camera[next + 4], colour_bgr);
    draw_projected_segment(image, camera, cone, corners_in_camera[i], corners_in_camera[i + 4],
                           colour_bgr);
  }
}

void draw_cross(cv::Mat& image, const Eigen::Vector2d& point_px, const cv::Scalar& colour_bgr,
                int size_px, const std::string& label) {
  check_image(image);
  if (size_px <= 0) {
    throw InvalidArgument("cross size must be > 0 pixels, got " + std::to_string(size_px));
  }
  const double half = 0.5 * size_px;
  const auto left = fixed_point(point_px - Eigen::Vector2d(half, 0));
  const auto right = fixed_point(point_px + Eigen::Vector2d(half, 0));
  const auto top = fixed_point(point_px - Eigen::Vector2d(0, half));
  const auto bottom = fixed_point(point_px + Eigen::Vector2d(0, half));
  if (!left || !right || !top || !bottom) return;
  cv::line(image, *left, *right, colour_bgr, 1, cv::LINE_AA, kShift);
  cv::line(image, *top, *bottom, colour_bgr, 1, cv::LINE_AA, kShift);
  if (!label.empty()) put_label(image, label, point_px, half + 2, 0.4, 1, colour_bgr);
}

}  // namespace waymark
