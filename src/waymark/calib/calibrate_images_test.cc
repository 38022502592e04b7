// End to end on rendered images: the sim renderer draws the board at varied poses through a
// distorted lens, CheckerboardDetector finds it, the calibration recovers the lens.

#include <waymark/calib/calibrate_images.h>

#include <iostream>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <waymark/calib/calibration_error.h>
#include <waymark/calib/check_calibration.h>
#include <waymark/calib/mat_frame_source_test.h>
#include <waymark/calib/synthetic_views_test.h>
#include <waymark/sim/renderer.h>
#include <waymark/sim/target_print_from_spec.h>

namespace waymark {
namespace {

constexpr char kSpec[] = "checkerboard:9x6:30mm";

// The lens of test::truth_camera() at half its resolution (640x360): rendering dominates the
// cost of these tests, most of all under the sanitizers.
Camera rendered_camera() { return test::truth_camera().scaled(0.5); }

// The renders are shared by the tests below.
const std::vector<cv::Mat>& rendered_views() {
  static const std::vector<cv::Mat> images = [] {
    const Camera truth = rendered_camera();
    const Checkerboard board({9, 6}, 0.03);
    std::mt19937_64 rng(31337);
    std::vector<cv::Mat> out;
    for (const Rigid3& pose : test::varied_poses(truth, board, 24, rng, 15)) {
      Scene scene;
      scene.camera = truth;
      scene.background.grey = 90;
      scene.noise_sigma_grey = 2.0;
      scene.blur.gaussian_sigma_px = 0.7;
      scene.targets.push_back({"board", target_print_from_spec(kSpec), pose});
      out.push_back(render(scene, out.size() + 1).gray);
    }
    return out;
  }();
  return images;
}

TEST(CalibrateImages, RecoversTheRenderedLens) {
  const Camera truth = rendered_camera();
  std::vector<cv::Mat> images(rendered_views().begin(), rendered_views().begin() + 20);
  test::MatFrameSource source(images);
  int progress_calls = 0;
  const ImageCalibration result =
      calibrate_images(source, Checkerboard({9, 6}, 0.03), {}, [&](const DetectionProgress& p) {
        ++progress_calls;
        EXPECT_EQ(p.frames_read, progress_calls);
      });
  EXPECT_EQ(progress_calls, 20);
  ASSERT_GE(result.detected.views.size(), 18u) << "the detector missed rendered boards";
  const Camera& c = result.calibration.fit.camera;
  EXPECT_NEAR(c.fx_px(), truth.fx_px(), 0.003 * truth.fx_px());
  EXPECT_NEAR(c.fy_px(), truth.fy_px(), 0.003 * truth.fy_px());
  EXPECT_NEAR(c.cx_px(), truth.cx_px(), 0.003 * truth.cx_px());
  EXPECT_NEAR(c.cy_px(), truth.cy_px(), 0.003 * truth.cy_px());
  EXPECT_NEAR(c.distortion().k1, truth.distortion().k1, 0.01);
  EXPECT_LT(result.calibration.fit.rms_px, 0.3);
  EXPECT_TRUE(result.calibration.rejected.empty());
  for (const CalibrationView& view : result.detected.views) {
    EXPECT_GT(view.blur_px, 0.5) << view.source;
    EXPECT_LT(view.blur_px, 1.6) << view.source;
  }
  EXPECT_FALSE(result.advice.empty());
  std::cout << "rendered: fx " << c.fx_px() << " fy " << c.fy_px() << " cx " << c.cx_px() << " cy "
            << c.cy_px() << " k1 " << c.distortion().k1 << " k2 " << c.distortion().k2 << " rms "
            << result.calibration.fit.rms_px << " px\n";
}

// A live camera never ends: max_views stops the reading once that many boards are found, and
// the frames after are not read at all.
TEST(CalibrateImages, MaxViewsStopsReadingOnceEnoughBoardsAreFound) {
  const std::vector<cv::Mat>& images = rendered_views();
  test::MatFrameSource source(images);
  ImageCalibrationOptions options;
  options.max_views = 12;
  int frames_read = 0;
  const ImageCalibration result =
      calibrate_images(source, Checkerboard({9, 6}, 0.03), options,
                       [&](const DetectionProgress& p) { frames_read = p.frames_read; });
  EXPECT_EQ(result.detected.views.size(), 12u);
  EXPECT_LT(frames_read, static_cast<int>(images.size()));
  EXPECT_LE(frames_read, 14) << "at most the two boards the detector may miss besides";

  options.max_views = -1;
  test::MatFrameSource again(images);
  EXPECT_THROW(calibrate_images(again, Checkerboard({9, 6}, 0.03), options, {}), InvalidArgument);
}

// The calibration holds on views it was not fitted to: their error is close to the fit's.
TEST(CalibrateImages, CheckOnHeldOutViewsGivesTheFitsError) {
  std::vector<cv::Mat> fit_images(rendered_views().begin(), rendered_views().begin() + 20);
  std::vector<cv::Mat> new_images(rendered_views().begin() + 20, rendered_views().end());
  const Checkerboard board({9, 6}, 0.03);
  test::MatFrameSource fit_source(fit_images);
  const ImageCalibration calibration = calibrate_images(fit_source, board, {}, {});
  test::MatFrameSource check_source(new_images);
  const CalibrationCheck check =
      check_calibration_images(check_source, calibration.calibration.fit.camera, board, {}, {});
  ASSERT_EQ(check.views.size(), 4u);
  EXPECT_LT(check.rms_px, 2 * calibration.calibration.fit.rms_px + 0.05);
  EXPECT_GE(check.max_view_rms_px, check.rms_px);

  // A wrong calibration shows: 3 % off in focal length.
  const Camera& c = calibration.calibration.fit.camera;
  const Camera wrong(1.03 * c.fx_px(), 1.03 * c.fy_px(), c.cx_px(), c.cy_px(), c.width_px(),
                     c.height_px(), c.distortion());
  test::MatFrameSource again(new_images);
  EXPECT_GT(check_calibration_images(again, wrong, board, {}, {}).rms_px, 3 * check.rms_px);
}

TEST(CalibrateImages, ImagesOfDifferentSizesAreRefused) {
  std::vector<cv::Mat> images(rendered_views().begin(), rendered_views().begin() + 3);
  cv::Mat small;
  cv::resize(images[1], small, cv::Size(320, 180));
  images[1] = small;
  test::MatFrameSource source(images);
  try {
    calibrate_images(source, Checkerboard({9, 6}, 0.03), {}, {});
    FAIL() << "expected CalibrationError";
  } catch (const CalibrationError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("frame1.png"), std::string::npos) << message;
    EXPECT_NE(message.find("320x180"), std::string::npos) << message;
    EXPECT_NE(message.find("640x360"), std::string::npos) << message;
  }
}

TEST(CalibrateImages, NoBoardInAnyImageIsAClearError) {
  std::vector<cv::Mat> images(4, cv::Mat(480, 640, CV_8UC1, cv::Scalar(128)));
  test::MatFrameSource source(images);
  try {
    calibrate_images(source, Checkerboard({9, 6}, 0.03), {}, {});
    FAIL() << "expected CalibrationError";
  } catch (const CalibrationError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("no complete checkerboard"), std::string::npos) << message;
    EXPECT_NE(message.find("4 frames"), std::string::npos) << message;
  }
}

TEST(CalibrateImages, TooFewViewsIsAClearError) {
  std::vector<cv::Mat> images(rendered_views().begin(), rendered_views().begin() + 2);
  test::MatFrameSource source(images);
  try {
    calibrate_images(source, Checkerboard({9, 6}, 0.03), {}, {});
    FAIL() << "expected CalibrationError";
  } catch (const CalibrationError& e) {
    EXPECT_NE(std::string(e.what()).find("at least 3 views"), std::string::npos) << e.what();
  }
}

TEST(CalibrateImages, CheckRefusesImagesOfAnotherSize) {
  std::vector<cv::Mat> images(rendered_views().begin(), rendered_views().begin() + 1);
  test::MatFrameSource source(images);
  const Camera other_size(500, 500, 319.5, 239.5, 640, 480);
  int frames_detected = 0;
  EXPECT_THROW(check_calibration_images(source, other_size, Checkerboard({9, 6}, 0.03), {},
                                        [&](const DetectionProgress&) { ++frames_detected; }),
               InvalidArgument);
  EXPECT_EQ(frames_detected, 0) << "the size is checked before the frame is detected";
}

}  // namespace
}  // namespace waymark
