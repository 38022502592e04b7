// Nothing is detected where there is no marker: seeded noise and natural photos, with every family
// configured at once (the loosest setting for false positives).
#include <waymark/detect/marker_detector.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace waymark {
namespace {

MarkerDetectorOptions all_families() {
  MarkerDetectorOptions options;
  options.families.clear();
  for (std::string_view name : marker_family_names()) options.families.emplace_back(name);
  return options;
}

std::string describe(const std::vector<MarkerDetection>& detections) {
  std::string text;
  for (const MarkerDetection& d : detections) {
    text += std::string(d.family->name()) + " id " + std::to_string(d.id) + " at (" +
            std::to_string(d.corners_px[0].x()) + ", " + std::to_string(d.corners_px[0].y()) +
            "); ";
  }
  return text;
}

TEST(MarkerDetectorFalsePositives, NoneOnSeededNoise) {
  const MarkerDetector detector(all_families());
  cv::RNG rng(20261214);
  for (const cv::Size size : {cv::Size(640, 480), cv::Size(333, 257)}) {
    for (const double sigma : {10.0, 40.0, 90.0}) {
      for (const double blur : {0.0, 1.0, 2.5}) {
        cv::Mat noise(size, CV_64FC1);
        rng.fill(noise, cv::RNG::NORMAL, 128.0, sigma);
        if (blur > 0) cv::GaussianBlur(noise, noise, cv::Size(), blur);
        cv::Mat gray;
        noise.convertTo(gray, CV_8UC1);
        const std::vector<MarkerDetection> detections = detector.detect(view_of(gray));
        EXPECT_TRUE(detections.empty())
            << size << " sigma " << sigma << " blur " << blur << ": " << describe(detections);
      }
    }
  }
  // Salt and pepper: black and white pixels only, the sharpest edges noise can have.
  cv::Mat binary(480, 640, CV_8UC1);
  rng.fill(binary, cv::RNG::UNIFORM, 0, 2);
  binary *= 255;
  EXPECT_TRUE(detector.detect(view_of(binary)).empty());
}

TEST(MarkerDetectorFalsePositives, NoneOnNaturalPhotos) {
  const std::filesystem::path folder = "/usr/share/doc/opencv-doc/examples/data";
  // The setup script installs opencv-doc; without it this test fails rather than passing unrun.
  ASSERT_TRUE(std::filesystem::is_directory(folder))
      << folder << " is missing: run scripts/setup.sh (it installs opencv-doc)";
  std::vector<std::filesystem::path> photos;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    const std::string ext = entry.path().extension().string();
    // Chessboards among them (left*/right* calibration shots, chessboard.png, board.jpg): dark
    // squares on light ones, the closest natural look-alike of a small marker.
    if (ext == ".jpg" || ext == ".png") photos.push_back(entry.path());
  }
  std::sort(photos.begin(), photos.end());
  ASSERT_GE(photos.size(), 10u);
  // Also with blobs cut at their necks, which tries the pieces of clutter that gives no quad.
  for (const bool cut_blob_necks : {false, true}) {
    MarkerDetectorOptions options = all_families();
    options.cut_blob_necks = cut_blob_necks;
    const MarkerDetector detector(options);
    for (const std::filesystem::path& path : photos) {
      const cv::Mat gray = cv::imread(path.string(), cv::IMREAD_GRAYSCALE);
      if (gray.empty()) continue;
      const std::vector<MarkerDetection> detections = detector.detect(view_of(gray));
      EXPECT_TRUE(detections.empty()) << path.filename() << (cut_blob_necks ? " (necks cut)" : "")
                                      << ": " << describe(detections);
    }
  }
}

// A 9 px patch of a screenshot in opencv-doc's html folder read as aruco_4x4_50 id 17 with no
// correction but 3 of its 16 cells uncertain: codes that match with 3 erasures are 2.4 % of all.
TEST(MarkerDetectorFalsePositives, NoneWhereOnlyUncertainCellsMakeTheCode) {
  const std::filesystem::path path =
      "/usr/share/doc/opencv-doc/opencv4/html/SuccessVisualStudioWindows.jpg";
  ASSERT_TRUE(std::filesystem::exists(path))
      << path << " is missing: run scripts/setup.sh (it installs opencv-doc)";
  const cv::Mat gray = cv::imread(path.string(), cv::IMREAD_GRAYSCALE);
  ASSERT_FALSE(gray.empty());
  const std::vector<MarkerDetection> detections =
      MarkerDetector(all_families()).detect(view_of(gray));
  EXPECT_TRUE(detections.empty()) << describe(detections);
}

}  // namespace
}  // namespace waymark
