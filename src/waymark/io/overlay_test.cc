#include <waymark/io/overlay.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <waymark/core/error.h>

namespace waymark {
namespace {

const Camera kCamera(500, 500, 319.5, 239.5, 640, 480);

cv::Mat black_image() { return cv::Mat(480, 640, CV_8UC3, cv::Scalar::all(0)); }

// True if a pixel within 2 px of `where` is mostly of the given BGR channel(s): those channels
// above 150, the others below 100.
bool colour_near(const cv::Mat& image, const Eigen::Vector2d& where, bool b, bool g, bool r) {
  const int cx = static_cast<int>(std::lround(where.x()));
  const int cy = static_cast<int>(std::lround(where.y()));
  for (int y = cy - 2; y <= cy + 2; ++y) {
    for (int x = cx - 2; x <= cx + 2; ++x) {
      if (x < 0 || y < 0 || x >= image.cols || y >= image.rows) continue;
      const cv::Vec3b p = image.at<cv::Vec3b>(y, x);
      const bool want[3] = {b, g, r};
      bool match = true;
      for (int c = 0; c < 3; ++c) match = match && (want[c] ? p[c] > 150 : p[c] < 100);
      if (match) return true;
    }
  }
  return false;
}

int lit_pixels(const cv::Mat& image) {
  int lit = 0;
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) lit += image.at<cv::Vec3b>(y, x) != cv::Vec3b(0, 0, 0);
  }
  return lit;
}

// Ideal pinhole of kCamera, written out here rather than taken from Camera::project.
Eigen::Vector2d pinhole(double x, double y, double z) {
  return {500 * x / z + 319.5, 500 * y / z + 239.5};
}

// The target faces the camera: its z axis points back toward the camera, y up in the image.
Rigid3 facing_camera(const Eigen::Vector3d& origin_in_camera) {
  return Rigid3::from_rvec_tvec(Eigen::Vector3d(std::numbers::pi, 0, 0), origin_in_camera);
}

TEST(DrawNumberedPoints, CirclesAndIndicesNearThePoints) {
  cv::Mat image = black_image();
  draw_numbered_points(image, {{100, 100}, {300.5, 200.25}});
  // Yellow: green and red.
  EXPECT_TRUE(colour_near(image, {103, 100}, false, true, true));
  EXPECT_TRUE(colour_near(image, {100, 97}, false, true, true));
  EXPECT_TRUE(colour_near(image, {297.5, 200.25}, false, true, true));
  EXPECT_EQ(image.at<cv::Vec3b>(100, 100), cv::Vec3b(0, 0, 0)) << "circles are not filled";
  // The digit "0" sits up and to the right of the first point.
  const cv::Mat label = image(cv::Rect(104, 85, 14, 14));
  EXPECT_GT(lit_pixels(label), 5);
  EXPECT_EQ(lit_pixels(image(cv::Rect(400, 300, 100, 100))), 0);
}

TEST(DrawNumberedPoints, WithoutIndicesOnlyCircles) {
  cv::Mat image = black_image();
  NumberedPointsOptions options;
  options.draw_indices = false;
  options.colour_bgr = cv::Scalar(255, 0, 0);
  draw_numbered_points(image, {{100, 100}}, options);
  EXPECT_TRUE(colour_near(image, {103, 100}, true, false, false));
  EXPECT_EQ(lit_pixels(image(cv::Rect(106, 85, 14, 12))), 0);
}

TEST(DrawNumberedPoints, PointsOutsideOrInvalidDoNotCrash) {
  cv::Mat image = black_image();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  draw_numbered_points(image, {{-50, -50}, {1e12, 5}, {nan, 3}, {2000, 2000}});
  EXPECT_EQ(lit_pixels(image), 0);
}

TEST(DrawAxes, AxesInTheirColoursWhereThePinholePutsThem) {
  cv::Mat image = black_image();
  draw_axes(image, kCamera, facing_camera({0.2, 0.15, 1.0}), 0.2);
  // Midpoints of each axis; in the camera frame x stays x, y flips, z comes toward us.
  EXPECT_TRUE(colour_near(image, pinhole(0.3, 0.15, 1.0), false, false, true)) << "x red";
  EXPECT_TRUE(colour_near(image, pinhole(0.2, 0.05, 1.0), false, true, false)) << "y green";
  EXPECT_TRUE(colour_near(image, pinhole(0.2, 0.15, 0.9), true, false, false)) << "z blue";
  // Near the tips too, and nothing beyond them.
  EXPECT_TRUE(colour_near(image, pinhole(0.39, 0.15, 1.0), false, false, true));
  EXPECT_FALSE(colour_near(image, pinhole(0.45, 0.15, 1.0), false, false, true));
  EXPECT_TRUE(colour_near(image, pinhole(0.2, -0.04, 1.0), false, true, false));
  EXPECT_FALSE(colour_near(image, pinhole(0.2, -0.1, 1.0), false, true, false));
  EXPECT_EQ(lit_pixels(image(cv::Rect(0, 0, 200, 150))), 0);
}

TEST(DrawAxes, NothingForATargetBehindTheCamera) {
  cv::Mat image = black_image();
  draw_axes(image, kCamera, facing_camera({0.0, 0.0, -1.0}), 0.3);
  EXPECT_EQ(lit_pixels(image), 0);
}

TEST(DrawAxes, AxisCrossingBehindTheCameraIsClippedNotWrapped) {
  cv::Mat image = black_image();
  // Origin 5 cm in front; the z axis runs 1 m back, through the camera plane.
  draw_axes(image, kCamera, facing_camera({0.01, 0.01, 0.05}), 1.0);
  EXPECT_GT(lit_pixels(image), 0);
  // The visible parts leave the origin right (x), up (y) and, for z, toward the image edge
  // in the origin's direction; no pixel may appear on the opposite side, where a point behind
  // the camera would land if it were projected anyway.
  EXPECT_EQ(lit_pixels(image(cv::Rect(0, 0, 300, 480))), 0);
}

// Pixels within 3 px of where `camera` projects some point of the target's three axes: where
// draw_axes may draw. Sampled every 0.1 mm of the axes.
cv::Mat axes_corridor(const Camera& camera, const Rigid3& camera_from_target, double length_m) {
  cv::Mat corridor(480, 640, CV_8UC1, cv::Scalar(0));
  const int samples = static_cast<int>(length_m / 1e-4);
  for (int axis = 0; axis < 3; ++axis) {
    for (int i = 0; i <= samples; ++i) {
      const Eigen::Vector3d in_target = Eigen::Vector3d::Unit(axis) * (length_m * i / samples);
      const std::optional<Eigen::Vector2d> px = camera.project(camera_from_target * in_target);
      if (!px || !px->allFinite() || px->cwiseAbs().maxCoeff() > 1e5) continue;
      cv::circle(
          corridor,
          cv::Point(static_cast<int>(std::lround(px->x())), static_cast<int>(std::lround(px->y()))),
          3, cv::Scalar(255), cv::FILLED);
    }
  }
  return corridor;
}

int lit_pixels_outside(const cv::Mat& image, const cv::Mat& corridor) {
  int outside = 0;
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      const cv::Vec3b p = image.at<cv::Vec3b>(y, x);
      // The anti-aliased stroke's faint fringe (a few grey levels) may reach past the corridor.
      const bool drawn = std::max({p[0], p[1], p[2]}) > 40;
      outside += drawn && corridor.at<uchar>(y, x) == 0;
    }
  }
  return outside;
}

// A lens of strong barrel distortion and axes 10 m long, reaching far out of the field of view:
// what is drawn lies on the axes' projection and nowhere else (no wrapped or folded strokes),
// and axes from a target near the middle are drawn.
TEST(DrawAxes, StrongDistortionAndFarAxesStayOnTheirProjection) {
  Distortion d;
  d.k1 = -0.45;
  d.k2 = 0.2;
  const Camera camera(400, 400, 320, 240, 640, 480, d);
  for (const Eigen::Vector3d& origin :
       {Eigen::Vector3d(-5.0, 0.5, 0.2), Eigen::Vector3d(0.0, 0.5, 0.2),
        Eigen::Vector3d(5.0, 0.5, 0.2), Eigen::Vector3d(0.1, 0.1, 1.0)}) {
    cv::Mat image = black_image();
    const Rigid3 pose = facing_camera(origin);
    draw_axes(image, camera, pose, 10.0);
    EXPECT_EQ(lit_pixels_outside(image, axes_corridor(camera, pose, 10.0)), 0)
        << origin.transpose();
    if (origin.z() == 1.0) {
      EXPECT_GT(lit_pixels(image), 200) << origin.transpose();
      const Eigen::Vector2d origin_px = *camera.project(origin);
      EXPECT_TRUE(colour_near(image, origin_px + Eigen::Vector2d(4, 0), false, false, true))
          << "the x axis leaves the origin in red";
    }
  }
}

TEST(DrawAxes, InvalidLengthOrImageIsInvalidArgument) {
  cv::Mat image = black_image();
  EXPECT_THROW(draw_axes(image, kCamera, Rigid3(), 0.0), InvalidArgument);
  EXPECT_THROW(draw_axes(image, kCamera, Rigid3(), std::nan("")), InvalidArgument);
  cv::Mat gray(480, 640, CV_8UC1, cv::Scalar(0));
  EXPECT_THROW(draw_axes(gray, kCamera, Rigid3(), 0.1), InvalidArgument);
  cv::Mat empty;
  EXPECT_THROW(draw_numbered_points(empty, {}), InvalidArgument);
}

TEST(DrawCube, EdgesOfBaseAndTopWhereThePinholePutsThem) {
  cv::Mat image = black_image();
  draw_cube(image, kCamera, facing_camera({0.0, 0.0, 1.0}), 0.2, cv::Scalar(255, 0, 255));
  // The base's top edge (y up in the target is -y in the camera), the top face 0.2 m nearer,
  // and a vertical edge between them; magenta is blue and red.
  EXPECT_TRUE(colour_near(image, pinhole(0.0, -0.1, 1.0), true, false, true)) << "base";
  EXPECT_TRUE(colour_near(image, pinhole(0.0, -0.1, 0.8), true, false, true)) << "top";
  EXPECT_TRUE(colour_near(image, pinhole(0.1, 0.1, 0.9), true, false, true)) << "side edge";
  EXPECT_EQ(lit_pixels(image(cv::Rect(310, 230, 20, 20))), 0);  // nothing inside the faces
}

TEST(DrawCube, NothingBehindTheCameraAndBadSideRejected) {
  cv::Mat image = black_image();
  draw_cube(image, kCamera, facing_camera({0.0, 0.0, -1.0}), 0.2);
  EXPECT_EQ(lit_pixels(image), 0);
  EXPECT_THROW(draw_cube(image, kCamera, Rigid3(), 0.0), InvalidArgument);
  EXPECT_THROW(draw_cube(image, kCamera, Rigid3(), std::nan("")), InvalidArgument);
}

TEST(DrawCross, ArmsAndLabelInTheColour) {
  cv::Mat image = black_image();
  draw_cross(image, {200, 100}, cv::Scalar(255, 0, 255), 11, "centre");
  EXPECT_TRUE(colour_near(image, {196, 100}, true, false, true));
  EXPECT_TRUE(colour_near(image, {200, 104}, true, false, true));
  EXPECT_EQ(image.at<cv::Vec3b>(96, 196), cv::Vec3b(0, 0, 0));
  EXPECT_EQ(image.at<cv::Vec3b>(100, 208), cv::Vec3b(0, 0, 0));
  EXPECT_GT(lit_pixels(image(cv::Rect(207, 80, 40, 15))), 10) << "label";
}

TEST(DrawCross, OutsideDoesNotCrashAndBadSizeIsRejected) {
  cv::Mat image = black_image();
  draw_cross(image, {-1000, 5000}, cv::Scalar(0, 255, 0), 9, "far");
  draw_cross(image, {1e30, 0}, cv::Scalar(0, 255, 0), 9);
  EXPECT_EQ(lit_pixels(image), 0);
  EXPECT_THROW(draw_cross(image, {10, 10}, cv::Scalar(0, 255, 0), 0), InvalidArgument);
}

TEST(NumberedPointsOptions, Validate) {
  NumberedPointsOptions options;
  options.validate();
  options.radius_px = 0;
  EXPECT_THROW(options.validate(), InvalidArgument);
  options = {};
  options.thickness_px = 0;
  EXPECT_THROW(options.validate(), InvalidArgument);
  options = {};
  options.font_scale = -1;
  EXPECT_THROW(options.validate(), InvalidArgument);
}

}  // namespace
}  // namespace waymark
