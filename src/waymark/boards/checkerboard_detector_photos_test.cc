// The detector on real photos: OpenCV's sample calibration images (opencv-doc, installed by
// scripts/setup.sh) with a 9x6 board, and natural photos that show no board.

#include <waymark/boards/checkerboard_detector.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace waymark {
namespace {

const std::string kDataDir = "/usr/share/doc/opencv-doc/examples/data/";

cv::Mat load(const std::string& name) {
  const std::string path = kDataDir + name;
  if (!std::filesystem::exists(path)) {
    ADD_FAILURE() << path << " is missing: install opencv-doc by running scripts/setup.sh";
    return {};
  }
  return cv::imread(path, cv::IMREAD_GRAYSCALE);
}

std::vector<std::string> board_photos() {
  std::vector<std::string> names;
  for (int k = 1; k <= 14; ++k) {
    if (k == 10) continue;  // the sample set has no left10.jpg
    names.push_back((k < 10 ? "left0" : "left") + std::to_string(k) + ".jpg");
  }
  return names;
}

cv::Size gray_size() { return cv::Size(640, 480); }  // every leftNN.jpg

// Mean grey of the printed square between corners (col, row) and (col + 1, row + 1).
double square_grey(const cv::Mat& gray, const std::vector<Eigen::Vector2d>& corners, int cols,
                   int col, int row) {
  const Eigen::Vector2d centre =
      0.25 * (corners[row * cols + col] + corners[row * cols + col + 1] +
              corners[(row + 1) * cols + col] + corners[(row + 1) * cols + col + 1]);
  return gray.at<std::uint8_t>(static_cast<int>(std::lround(centre.y())),
                               static_cast<int>(std::lround(centre.x())));
}

// The photos have no ground truth. The criterion for them (issue 2, the author's decision):
// our corners agree with OpenCV's cv::cornerSubPix started from them to within 0.1 px mean, and of
// the three corner sets (ours, cornerSubPix's, cv::findChessboardCornersSB's) ours calibrate the
// camera with the lowest RMS. findChessboardCornersSB (CALIB_CB_NORMALIZE_IMAGE: of the flag sets
// tried, the fastest that finds the board in all 13 photos) is no ground truth on these blurred
// JPEGs and our corners are not tuned toward it; it stays as a witness that both find the board
// in the same place. One test, so that OpenCV's slow detector runs once per photo.
TEST(CheckerboardDetectorPhotos, FindsTheBoardInEverySamplePhotoAndCalibratesBest) {
  const CheckerboardGrid grid{9, 6};
  const CheckerboardDetector detector(grid);
  std::vector<cv::Point3f> board;
  for (int row = 0; row < grid.rows; ++row) {
    for (int col = 0; col < grid.cols; ++col) board.emplace_back(col, row, 0);
  }
  std::vector<std::vector<cv::Point3f>> board_points;
  std::vector<std::vector<cv::Point2f>> ours, subpix_sets, sb_sets;
  double sum_mean_sb = 0, sum_mean_subpix = 0;
  for (const std::string& name : board_photos()) {
    const cv::Mat gray = load(name);
    ASSERT_FALSE(gray.empty()) << name;
    const auto found = detector.detect(view_of(gray));
    ASSERT_TRUE(found) << name;
    ASSERT_EQ(found->corners_px.size(), 54u) << name;
    EXPECT_FALSE(found->orientation_ambiguous) << name;
    // Our order follows the print: the square between corners 0 and 10 is black and its
    // neighbour along the first row white, in every photo.
    EXPECT_LT(square_grey(gray, found->corners_px, 9, 0, 0) + 40,
              square_grey(gray, found->corners_px, 9, 1, 0))
        << name;
    std::vector<cv::Point2f> mine;
    for (const Eigen::Vector2d& c : found->corners_px) mine.emplace_back(c.x(), c.y());

    // cornerSubPix with the window OpenCV's calibration sample uses (11x11).
    std::vector<cv::Point2f> subpix = mine;
    cv::cornerSubPix(gray, subpix, cv::Size(5, 5), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 100, 1e-4));
    double mean_subpix = 0;
    for (int k = 0; k < 54; ++k) mean_subpix += cv::norm(mine[k] - subpix[k]) / 54;
    EXPECT_LT(mean_subpix, 0.15) << name;
    sum_mean_subpix += mean_subpix;

    std::vector<cv::Point2f> sb;
    ASSERT_TRUE(cv::findChessboardCornersSB(gray, cv::Size(9, 6), sb, cv::CALIB_CB_NORMALIZE_IMAGE))
        << name;
    // OpenCV may start at either end; compare in the order that fits.
    if (cv::norm(mine[0] - sb[0]) > cv::norm(mine[0] - sb[53])) std::reverse(sb.begin(), sb.end());
    double mean_sb = 0;
    for (int k = 0; k < 54; ++k) mean_sb += cv::norm(mine[k] - sb[k]) / 54;
    EXPECT_LT(mean_sb, 0.3) << name;
    sum_mean_sb += mean_sb;

    board_points.push_back(board);
    ours.push_back(mine);
    subpix_sets.push_back(subpix);
    sb_sets.push_back(sb);
  }
  const double photos = static_cast<double>(ours.size());
  EXPECT_LT(sum_mean_subpix / photos, 0.1);

  // Calibrating the camera from each corner set tells which is the most consistent one (the
  // lowest reprojection error).
  const auto calibration_rms = [&](const std::vector<std::vector<cv::Point2f>>& corners) {
    cv::Mat camera, distortion;
    std::vector<cv::Mat> rvecs, tvecs;
    return cv::calibrateCamera(board_points, corners, gray_size(), camera, distortion, rvecs,
                               tvecs);
  };
  const double ours_rms = calibration_rms(ours);
  const double subpix_rms = calibration_rms(subpix_sets);
  const double sb_rms = calibration_rms(sb_sets);
  EXPECT_LE(ours_rms, subpix_rms);
  EXPECT_LE(ours_rms, sb_rms);
  std::cout << "left01..left14: mean distance to cornerSubPix " << sum_mean_subpix / photos
            << " px, to findChessboardCornersSB " << sum_mean_sb / photos
            << " px; calibration RMS ours " << ours_rms << " px, cornerSubPix " << subpix_rms
            << " px, findChessboardCornersSB " << sb_rms << " px\n";
}

TEST(CheckerboardDetectorPhotos, NoBoardInNaturalPhotos) {
  const CheckerboardDetector detector({9, 6});
  const CheckerboardDetector small({4, 3});
  for (const std::string name :
       {"baboon.jpg", "fruits.jpg", "building.jpg", "home.jpg", "messi5.jpg", "starry_night.jpg",
        "aero1.jpg", "smarties.png", "HappyFish.jpg", "orange.jpg", "butterfly.jpg"}) {
    const cv::Mat gray = load(name);
    ASSERT_FALSE(gray.empty()) << name;
    EXPECT_FALSE(detector.detect(view_of(gray))) << name;
    EXPECT_FALSE(small.detect(view_of(gray))) << name;
  }
}

}  // namespace
}  // namespace waymark
