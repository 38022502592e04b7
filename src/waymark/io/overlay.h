#pragma once
// Debug drawing on 8-bit BGR images (CV_8UC3): detected points, target axes, crosses. Colours
// are BGR cv::Scalar, as everywhere in OpenCV. Coordinates follow waymark's pixel convention
// ((0,0) is the centre of the top-left pixel) and are drawn with 1/16-pixel precision, so
// sub-pixel corners land where they belong. Anything outside the image is clipped; points that
// are not finite or lie absurdly far outside (> 100000 px) are skipped. Every function throws
// InvalidArgument for an image that is not a non-empty CV_8UC3 and for invalid options.

#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include <waymark/core/camera.h>
#include <waymark/core/rigid3.h>

namespace waymark {

struct NumberedPointsOptions {
  // Colour of the circles and numbers. Default yellow, which stands out on gray images and on
  // the red/green/blue axes.
  cv::Scalar colour_bgr = cv::Scalar(0, 255, 255);
  // Circle radius, pixels. Raise it on large images. > 0, default 3.
  double radius_px = 3.0;
  // Line width of circles and text, pixels. >= 1, default 1.
  int thickness_px = 1;
  // Draw each point's index (its position in the list) beside it; turn off when many points
  // crowd together. Default on.
  bool draw_indices = true;
  // Height scale of the numbers (OpenCV's font scale; 0.4 gives ~9 px digits). > 0.
  double font_scale = 0.4;

  // Throws InvalidArgument naming the bad field.
  void validate() const;
};

// A small circle at each point and, if enabled, its index to the upper right.
void draw_numbered_points(cv::Mat& image, const std::vector<Eigen::Vector2d>& points_px,
                          const NumberedPointsOptions& options = {});

// The target frame's axes from its origin, each `axis_length_m` long: x red (0,0,255),
// y green (0,255,0), z blue (255,0,0), 2 px wide, projected through `camera` with its
// distortion (so axes bend as the lens bends them). Parts of an axis behind the camera, or so
// far outside the field of view that the distortion model means nothing there (beyond 1.25x
// the image corners' angle from the axis), are not drawn; the rest is. Throws InvalidArgument
// unless axis_length_m is finite and > 0.
void draw_axes(cv::Mat& image, const Camera& camera, const Rigid3& camera_from_target,
               double axis_length_m);

// The edges of a cube standing on the target's face: its base the square of side `side_m`
// centred on the target's origin in its plane z = 0, its top at z = side_m (out of the face),
// projected and clipped as draw_axes does, 2 px wide in `colour_bgr`. On a marker pose it shows
// at a glance which way the face points, so a flipped (ambiguous) pose stands out. Throws
// InvalidArgument unless side_m is finite and > 0.
void draw_cube(cv::Mat& image, const Camera& camera, const Rigid3& camera_from_target,
               double side_m, const cv::Scalar& colour_bgr = cv::Scalar(255, 0, 255));

// A "+" of `size_px` total width (> 0) centred on the point, 1 px wide, with `label` (may be
// empty) to its upper right in the same colour.
void draw_cross(cv::Mat& image, const Eigen::Vector2d& point_px, const cv::Scalar& colour_bgr,
                int size_px, const std::string& label = "");

}  // namespace waymark
