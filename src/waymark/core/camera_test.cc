#include <waymark/core/camera.h>

#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include <waymark/core/error.h>

namespace waymark {
namespace {

Camera distorted_camera() {
  Distortion d;
  d.k1 = -0.28;
  d.k2 = 0.09;
  d.p1 = 0.0012;
  d.p2 = -0.0007;
  d.k3 = -0.01;
  return Camera(640, 645, 320.5, 241.2, 640, 480, d);
}

TEST(Camera, ProjectMatchesOpenCv) {
  const Camera cam = distorted_camera();
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  std::vector<cv::Point3d> points;
  for (int i = 0; i < 50; ++i) points.emplace_back(u(rng), u(rng) * 0.75, 1.0 + u(rng) + 0.6);
  std::vector<cv::Point2d> expected;
  cv::projectPoints(points, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), cam.camera_matrix(),
                    cam.distortion_coefficients(), expected);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto px = cam.project({points[i].x, points[i].y, points[i].z});
    ASSERT_TRUE(px.has_value());
    EXPECT_NEAR(px->x(), expected[i].x, 1e-9);
    EXPECT_NEAR(px->y(), expected[i].y, 1e-9);
  }
}

TEST(Camera, RationalModelMatchesOpenCv) {
  Distortion d;
  d.k1 = 0.5;
  d.k2 = -0.1;
  d.k4 = 0.45;
  d.k5 = -0.05;
  d.k6 = 0.01;
  const Camera cam(800, 800, 640, 360, 1280, 720, d);
  std::vector<cv::Point3d> points = {{0.3, 0.2, 1.0}, {-0.5, 0.25, 1.2}};
  std::vector<cv::Point2d> expected;
  cv::projectPoints(points, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), cam.camera_matrix(),
                    cam.distortion_coefficients(), expected);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto px = cam.project({points[i].x, points[i].y, points[i].z});
    EXPECT_NEAR(px->x(), expected[i].x, 1e-9);
    EXPECT_NEAR(px->y(), expected[i].y, 1e-9);
  }
}

TEST(Camera, UndistortInvertsDistortOverTheWholeImage) {
  const Camera cam = distorted_camera();
  for (double y = 0; y < 480; y += 37) {
    for (double x = 0; x < 640; x += 41) {
      const Eigen::Vector2d px(x, y);
      const Eigen::Vector2d n = cam.undistort_to_normalized(px);
      EXPECT_LT((cam.distort_normalized(n) - px).norm(), 1e-8) << x << "," << y;
    }
  }
}

TEST(Camera, PointsBehindTheCameraDoNotProject) {
  const Camera cam = distorted_camera();
  EXPECT_FALSE(cam.project({0, 0, 0}).has_value());
  EXPECT_FALSE(cam.project({0.1, 0, -1}).has_value());
}

TEST(Camera, RayPointsAtTheProjectedPixel) {
  const Camera cam = distorted_camera();
  const Eigen::Vector3d p(0.2, -0.1, 2.0);
  const Eigen::Vector2d px = *cam.project(p);
  EXPECT_LT((cam.ray(px) - p.normalized()).norm(), 1e-9);
}

TEST(Camera, ScaledKeepsPixelCentreConvention) {
  const Camera cam = Camera::from_horizontal_fov_deg(60, 640, 480);
  const Camera half = cam.scaled(0.5);
  EXPECT_EQ(half.width_px(), 320);
  const Eigen::Vector3d p(0.1, 0.05, 1.0);
  // A pixel of the half image covers 2x2 full pixels: centres map as x_half = (x + 0.5)/2 - 0.5.
  const Eigen::Vector2d full = *cam.project(p);
  const Eigen::Vector2d small = *half.project(p);
  EXPECT_NEAR(small.x(), (full.x() + 0.5) / 2 - 0.5, 1e-9);
  EXPECT_NEAR(small.y(), (full.y() + 0.5) / 2 - 0.5, 1e-9);
}

TEST(Camera, RejectsBadValues) {
  EXPECT_THROW(Camera(0, 500, 320, 240, 640, 480), InvalidArgument);
  EXPECT_THROW(Camera(500, 500, 320, 240, 0, 480), InvalidArgument);
  EXPECT_THROW(Camera(500, 500, 320, 240, 40000, 480), InvalidArgument);
  EXPECT_NO_THROW(Camera(500, 500, 320, 240, Camera::kMaxImageSidePx, 480));
  EXPECT_THROW(Camera::from_opencv(cv::Mat::eye(2, 2, CV_64F), cv::Mat(), 640, 480),
               InvalidArgument);
  EXPECT_THROW(
      Camera::from_opencv(cv::Mat::eye(3, 3, CV_64F), cv::Mat::zeros(1, 3, CV_64F), 640, 480),
      InvalidArgument);
}

TEST(Camera, OpenCvRoundTrip) {
  const Camera cam = distorted_camera();
  const Camera back =
      Camera::from_opencv(cam.camera_matrix(), cam.distortion_coefficients(), 640, 480);
  EXPECT_EQ(back.distortion().opencv_order(), cam.distortion().opencv_order());
  EXPECT_EQ(back.fx_px(), cam.fx_px());
  EXPECT_EQ(back.cy_px(), cam.cy_px());
}

}  // namespace
}  // namespace waymark
