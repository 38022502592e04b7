#include <waymark/calib/calibration_files.h>

#include <fstream>
#include <random>
#include <sstream>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <waymark/calib/calibration_error.h>
#include <waymark/calib/calibration_report.h>
#include <waymark/calib/check_report.h>
#include <waymark/calib/mat_frame_source_test.h>
#include <waymark/calib/synthetic_views_test.h>
#include <waymark/core/error.h>
#include <waymark/io/camera_file.h>
#include <waymark/io/temp_folder_test.h>

namespace waymark {
namespace {

const Checkerboard kBoard({9, 6}, 0.03);

ImageCalibration synthetic_calibration() {
  const Camera truth = test::truth_camera();
  std::mt19937_64 rng(2024);
  DetectedViews detected;
  detected.views =
      test::noisy_views(truth, kBoard, test::varied_poses(truth, kBoard, 8, rng), 0.2, rng);
  detected.views[0].blur_px = 0.8;
  detected.frames_without_board = {"empty.png"};
  detected.width_px = 1280;
  detected.height_px = 720;
  return calibrate_detected_views(detected, {});
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream out;
  out << in.rdbuf();
  return out.str();
}

TEST(CalibrationFiles, WritesWhatOpenCvsSampleWritesAndARosFile) {
  const TempFolder folder;
  const ImageCalibration calibration = synthetic_calibration();
  CalibrationOutputs outputs;
  outputs.camera_file = folder / "camera.yml";
  outputs.ros_file = folder / "camera_info.yaml";
  write_calibration_files(outputs, calibration);

  cv::FileStorage storage(outputs.camera_file.string(), cv::FileStorage::READ);
  ASSERT_TRUE(storage.isOpened());
  cv::Mat camera_matrix, distortion, per_view;
  storage["camera_matrix"] >> camera_matrix;
  storage["distortion_coefficients"] >> distortion;
  storage["per_view_reprojection_errors"] >> per_view;
  const Camera& fitted = calibration.calibration.fit.camera;
  EXPECT_NEAR(camera_matrix.at<double>(0, 0), fitted.fx_px(), 1e-9);
  EXPECT_NEAR(distortion.at<double>(0), fitted.distortion().k1, 1e-12);
  EXPECT_EQ(static_cast<int>(storage["image_width"]), 1280);
  EXPECT_EQ(static_cast<int>(storage["image_height"]), 720);
  EXPECT_NEAR(static_cast<double>(storage["avg_reprojection_error"]),
              calibration.calibration.fit.rms_px, 1e-12);
  ASSERT_EQ(per_view.total(), 8u);
  EXPECT_NEAR(per_view.at<double>(3), calibration.calibration.fit.views[3].rms_px, 1e-12);

  EXPECT_NEAR(load_camera(*outputs.ros_file).fy_px(), fitted.fy_px(), 1e-6);
  const cv::Mat picture = cv::imread((folder / "camera_coverage.png").string());
  EXPECT_EQ(picture.size(), cv::Size(1280, 720));
}

TEST(CalibrationFiles, CoveragePictureSitsBesideTheCameraFile) {
  EXPECT_EQ(coverage_image_path("out/cam.yml"), std::filesystem::path("out/cam_coverage.png"));
  EXPECT_EQ(coverage_image_path("cam.xml"), std::filesystem::path("cam_coverage.png"));
}

TEST(CalibrationFiles, AnOutputThatCannotBeWrittenIsAnIoError) {
  const TempFolder folder;
  try {
    check_output_writable(folder / "missing" / "camera.yml");
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
  }
  EXPECT_THROW(check_output_writable(folder.path()), IoError);
  CalibrationOutputs outputs;
  outputs.camera_file = folder / "missing" / "camera.yml";
  EXPECT_THROW(write_calibration_files(outputs, synthetic_calibration()), IoError);
}

// A run that fails (no board anywhere, or an unwritable ROS path found before detection)
// leaves the existing calibration byte for byte.
TEST(CalibrationFiles, AFailedRunLeavesTheExistingCalibrationUntouched) {
  const TempFolder folder;
  const std::filesystem::path camera_file = folder / "camera.yml";
  const std::string old_content = "%YAML:1.0\nimage_width: 640\n";
  std::ofstream(camera_file) << old_content;
  CalibrationOutputs outputs;
  outputs.camera_file = camera_file;

  test::MatFrameSource blank(
      {cv::Mat(480, 640, CV_8UC1, cv::Scalar(128)), cv::Mat(480, 640, CV_8UC1, cv::Scalar(200))});
  EXPECT_THROW(calibrate_and_save(blank, kBoard, {}, outputs, {}), CalibrationError);
  EXPECT_EQ(read_text(camera_file), old_content);

  outputs.ros_file = folder / "no" / "such" / "folder" / "info.yaml";
  test::MatFrameSource never_read({});
  EXPECT_THROW(calibrate_and_save(never_read, kBoard, {}, outputs, {}), IoError);
  EXPECT_EQ(read_text(camera_file), old_content);
  EXPECT_FALSE(std::filesystem::exists(folder / "camera_coverage.png"));
}

TEST(CalibrationReport, JsonSummaryHoldsTheFiguresAUserNeeds) {
  const ImageCalibration calibration = synthetic_calibration();
  const nlohmann::json json = calibration_json(calibration);
  EXPECT_EQ(json.at("image_width"), 1280);
  EXPECT_EQ(json.at("model"), "k1k2p1p2k3");
  EXPECT_NEAR(json.at("camera").at("fx_px").get<double>(),
              calibration.calibration.fit.camera.fx_px(), 1e-9);
  EXPECT_GT(json.at("std_dev").at("distortion").at("k1").get<double>(), 0);
  EXPECT_EQ(json.at("std_dev").at("distortion").at("k4").get<double>(), 0);
  EXPECT_EQ(json.at("frames_read"), 9);
  EXPECT_EQ(json.at("views_used"), 8);
  ASSERT_EQ(json.at("views").size(), 8u);
  EXPECT_EQ(json.at("views")[0].at("blur_px"), 0.8);
  EXPECT_TRUE(json.at("views")[1].at("blur_px").is_null());
  EXPECT_GT(json.at("views")[0].at("tilt_deg").get<double>(), 30);
  EXPECT_EQ(json.at("frames_without_board")[0], "empty.png");
  EXPECT_EQ(json.at("coverage").at("map").size(), 5u);
  EXPECT_FALSE(json.at("advice").empty());

  std::ostringstream text;
  write_calibration_report(text, calibration);
  for (const char* expected :
       {"fx ", "k3 ", "+- ", "px RMS over all views", "view0", "no board in 1 frames: empty.png",
        "coverage: corners in", "advice:\n  - take more views: only 8"}) {
    EXPECT_NE(text.str().find(expected), std::string::npos) << expected << "\n" << text.str();
  }
  EXPECT_EQ(text.str().find("k4 "), std::string::npos);
}

TEST(CalibrationCheckReport, JsonAndTextGiveOverallAndPerViewError) {
  CalibrationCheck check;
  check.views.push_back({"a.png", 0.25, Rigid3(Eigen::Quaterniond::Identity(), {0, 0, 2})});
  check.views.push_back({"b.png", 0.35, Rigid3(Eigen::Quaterniond::Identity(), {0, 0, 1})});
  check.rms_px = 0.304;
  check.max_view_rms_px = 0.35;
  check.frames_without_board = {"c.png"};
  const nlohmann::json json = calibration_check_json(check);
  EXPECT_EQ(json.at("views_checked"), 2);
  EXPECT_EQ(json.at("rms_px"), 0.304);
  EXPECT_EQ(json.at("views")[1].at("source"), "b.png");
  EXPECT_EQ(json.at("views")[0].at("distance_m"), 2.0);
  std::ostringstream text;
  write_calibration_check_report(text, check);
  EXPECT_NE(text.str().find("checked on 2 views: 0.304 px RMS, worst view 0.350 px"),
            std::string::npos)
      << text.str();
}

}  // namespace
}  // namespace waymark
