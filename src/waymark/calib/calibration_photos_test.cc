// Calibration on real photos: OpenCV's sample images left01..left14.jpg (opencv-doc, installed
// by scripts/setup.sh; 13 files, a 9x6 inner-corner board of 25 mm squares, 640x480), compared
// with OpenCV's own pipeline on the same images as its calibration sample runs it:
// findChessboardCorners + cornerSubPix, then calibrateCamera.

#include <waymark/calib/calibrate_images.h>

#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <waymark/io/frame_source.h>

namespace waymark {
namespace {

const std::string kDataDir = "/usr/share/doc/opencv-doc/examples/data/";

std::vector<std::string> photo_paths() {
  std::vector<std::string> paths;
  for (int k = 1; k <= 14; ++k) {
    if (k == 10) continue;  // the sample set has no left10.jpg
    paths.push_back(kDataDir + (k < 10 ? "left0" : "left") + std::to_string(k) + ".jpg");
  }
  return paths;
}

bool photos_present() {
  for (const std::string& path : photo_paths()) {
    if (!std::filesystem::exists(path)) {
      ADD_FAILURE() << path << " is missing: install opencv-doc by running scripts/setup.sh";
      return false;
    }
  }
  return true;
}

struct OpenCvCalibration {
  cv::Mat camera_matrix;
  double rms_px = 0;
};

OpenCvCalibration opencv_sample_calibration() {
  const cv::Size pattern(9, 6);
  std::vector<cv::Point3f> board;
  for (int row = 0; row < pattern.height; ++row) {
    for (int col = 0; col < pattern.width; ++col) board.emplace_back(0.025f * col, 0.025f * row, 0);
  }
  std::vector<std::vector<cv::Point3f>> object_points;
  std::vector<std::vector<cv::Point2f>> image_points;
  cv::Size size;
  for (const std::string& path : photo_paths()) {
    const cv::Mat gray = cv::imread(path, cv::IMREAD_GRAYSCALE);
    size = gray.size();
    std::vector<cv::Point2f> corners;
    if (!cv::findChessboardCorners(gray, pattern, corners,
                                   cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE)) {
      continue;
    }
    cv::cornerSubPix(gray, corners, cv::Size(11, 11), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 0.0001));
    object_points.push_back(board);
    image_points.push_back(corners);
  }
  OpenCvCalibration out;
  cv::Mat distortion;
  std::vector<cv::Mat> rvecs, tvecs;
  out.rms_px = cv::calibrateCamera(object_points, image_points, size, out.camera_matrix, distortion,
                                   rvecs, tvecs);
  std::cout << "OpenCV: " << image_points.size() << " views, rms " << out.rms_px << " px\n";
  return out;
}

TEST(CalibrationPhotos, MatchesOpenCvsOwnCalibrationOfTheSamplePhotos) {
  if (!photos_present()) return;
  const OpenCvCalibration reference = opencv_sample_calibration();
  const std::unique_ptr<FrameSource> source = open_frame_source(photo_paths());
  const ImageCalibration ours = calibrate_images(*source, Checkerboard({9, 6}, 0.025), {}, {});
  const Camera& c = ours.calibration.fit.camera;
  const cv::Mat& k = reference.camera_matrix;
  std::cout << "waymark: " << ours.calibration.fit.views.size() << " views, rms "
            << ours.calibration.fit.rms_px << " px; fx " << c.fx_px() << " (OpenCV "
            << k.at<double>(0, 0) << ") fy " << c.fy_px() << " (" << k.at<double>(1, 1) << ") cx "
            << c.cx_px() << " (" << k.at<double>(0, 2) << ") cy " << c.cy_px() << " ("
            << k.at<double>(1, 2) << ")\n";
  EXPECT_EQ(ours.detected.views.size(), 13u);
  EXPECT_LE(ours.calibration.fit.rms_px, reference.rms_px);
  EXPECT_NEAR(c.fx_px(), k.at<double>(0, 0), 0.01 * k.at<double>(0, 0));
  EXPECT_NEAR(c.fy_px(), k.at<double>(1, 1), 0.01 * k.at<double>(1, 1));
  EXPECT_NEAR(c.cx_px(), k.at<double>(0, 2), 0.01 * k.at<double>(0, 2));
  EXPECT_NEAR(c.cy_px(), k.at<double>(1, 2), 0.01 * k.at<double>(1, 2));
  // Sharp photos: no view is reported as blurred.
  for (const std::string& line : ours.advice) {
    EXPECT_EQ(line.find("blurred"), std::string::npos) << line;
  }
}

}  // namespace
}  // namespace waymark
