#include <waymark/calib/sharpness.h>

#include <gtest/gtest.h>

#include <waymark/core/error.h>
#include <waymark/sim/renderer.h>
#include <waymark/sim/target_print_from_spec.h>

namespace waymark {
namespace {

// A 9x6 board of 30 mm squares (about 45 px) seen obliquely, blurred by `sigma_px`.
RenderedImage blurred_board(double sigma_px) {
  Scene scene;
  scene.camera = Camera(800, 800, 319.5, 239.5, 640, 480);
  scene.background.grey = 100;
  scene.blur.gaussian_sigma_px = sigma_px;
  scene.noise_sigma_grey = 1.5;
  scene.targets.push_back({"board", target_print_from_spec("checkerboard:9x6:30mm"),
                           Rigid3::from_rpy_deg({165, 20, 8}, {0.0, 0.0, 0.55})});
  return render(scene, 3);
}

double measured_blur(double sigma_px) {
  const RenderedImage image = blurred_board(sigma_px);
  return estimate_edge_blur_px(image.gray, {9, 6}, image.truth[0].keypoints_px);
}

TEST(Sharpness, MeasuresTheGaussianBlurOfTheEdges) {
  // The pixel's own area adds a variance of 1/12 px^2 and the bilinear sampling a little more.
  EXPECT_NEAR(measured_blur(3.0), 3.0, 0.35);
  EXPECT_NEAR(measured_blur(1.5), 1.5, 0.3);
  const double sharp = measured_blur(0.0);
  EXPECT_GT(sharp, 0.2);
  EXPECT_LT(sharp, 0.9);
}

TEST(Sharpness, UnmeasurableWhenTheSquaresAreTiny) {
  cv::Mat gray(100, 100, CV_8UC1, cv::Scalar(128));
  std::vector<Eigen::Vector2d> corners;
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) corners.emplace_back(40 + 3 * col, 40 + 3 * row);
  }
  EXPECT_LT(estimate_edge_blur_px(gray, {3, 3}, corners), 0);
}

TEST(Sharpness, RefusesWrongInput) {
  const cv::Mat colour(100, 100, CV_8UC3, cv::Scalar::all(128));
  const std::vector<Eigen::Vector2d> corners(9, Eigen::Vector2d(50, 50));
  EXPECT_THROW(estimate_edge_blur_px(colour, {3, 3}, corners), InvalidArgument);
  const cv::Mat gray(100, 100, CV_8UC1, cv::Scalar(128));
  EXPECT_THROW(estimate_edge_blur_px(gray, {4, 3}, corners), InvalidArgument);
}

}  // namespace
}  // namespace waymark
