#include <waymark/detect/internal/blob_necks.h>

#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <waymark/detect/internal/blob_segmentation.h>

namespace waymark::internal {
namespace {

// The blobs of a CV_8UC1 mask (set components only).
std::vector<Blob> blobs_of(const cv::Mat& mask) {
  const BlobSegmentation segmentation(mask, true, false);
  return segmentation.blobs();
}

// The number of set components of a mask as cut_blob_at_necks() gives it.
int components(const cv::Mat& piece) {
  cv::Mat labels;
  return cv::connectedComponents(piece, labels, 8) - 1;  // less the background
}

// Two dark squares (grey 30) on paper (200), joined by a strip of paper 2 px wide that is as dark
// as the squares in the mask: the mask a narrow margin between a border and a dark face gives.
struct Joined {
  cv::Mat gray = cv::Mat(40, 70, CV_8UC1, cv::Scalar(200));
  cv::Mat mask = cv::Mat::zeros(40, 70, CV_8UC1);
  Joined() {
    cv::rectangle(gray, cv::Rect(5, 5, 28, 28), cv::Scalar(30), cv::FILLED);
    cv::rectangle(gray, cv::Rect(35, 5, 28, 28), cv::Scalar(30), cv::FILLED);
    cv::rectangle(gray, cv::Rect(33, 5, 2, 28), cv::Scalar(150), cv::FILLED);
    cv::rectangle(mask, cv::Rect(5, 5, 58, 28), cv::Scalar(255), cv::FILLED);
  }
};

TEST(BlobNecks, CutsAtALightRidgeTheMaskTookForDark) {
  const Joined scene;
  const std::vector<Blob> blobs = blobs_of(scene.mask);
  ASSERT_EQ(blobs.size(), 1u);
  cv::Point origin;
  const cv::Mat cut = cut_blob_at_necks(scene.gray, scene.mask, blobs[0], origin);
  EXPECT_EQ(origin, cv::Point(4, 4));
  EXPECT_EQ(cut.size(), cv::Size(60, 30));
  EXPECT_EQ(components(cut), 2);
  // The squares keep their pixels; the ridge is unset.
  EXPECT_EQ(cut.at<std::uint8_t>(cv::Point(5, 5) - origin), 255);
  EXPECT_EQ(cut.at<std::uint8_t>(cv::Point(62, 32) - origin), 255);
  EXPECT_EQ(cut.at<std::uint8_t>(cv::Point(33, 20) - origin), 0);
}

TEST(BlobNecks, PartsBlobsThatTouchOnlyAtACorner) {
  // Flat grey: no ridge anywhere, only the diagonal link.
  const cv::Mat gray(30, 30, CV_8UC1, cv::Scalar(100));
  cv::Mat mask = cv::Mat::zeros(30, 30, CV_8UC1);
  cv::rectangle(mask, cv::Rect(2, 2, 12, 12), cv::Scalar(255), cv::FILLED);
  cv::rectangle(mask, cv::Rect(14, 14, 12, 12), cv::Scalar(255), cv::FILLED);
  const std::vector<Blob> blobs = blobs_of(mask);
  ASSERT_EQ(blobs.size(), 1u);
  cv::Point origin;
  const cv::Mat cut = cut_blob_at_necks(gray, mask, blobs[0], origin);
  EXPECT_EQ(components(cut), 2);
  // Only the corner pixel goes.
  EXPECT_EQ(cv::countNonZero(cut), cv::countNonZero(mask) - 1);
}

TEST(BlobNecks, LeavesOutOtherBlobsInTheBox) {
  // A ring, and a separate square inside it: only the ring's pixels come back.
  const cv::Mat gray(40, 40, CV_8UC1, cv::Scalar(100));
  cv::Mat mask = cv::Mat::zeros(40, 40, CV_8UC1);
  cv::rectangle(mask, cv::Rect(2, 2, 36, 36), cv::Scalar(255), 4);
  cv::rectangle(mask, cv::Rect(15, 15, 10, 10), cv::Scalar(255), cv::FILLED);
  const std::vector<Blob> blobs = blobs_of(mask);
  ASSERT_EQ(blobs.size(), 2u);
  const Blob& ring =
      blobs[0].max_x - blobs[0].min_x > blobs[1].max_x - blobs[1].min_x ? blobs[0] : blobs[1];
  cv::Point origin;
  const cv::Mat cut = cut_blob_at_necks(gray, mask, ring, origin);
  EXPECT_EQ(cut.at<std::uint8_t>(cv::Point(20, 20) - origin), 0);
  EXPECT_EQ(components(cut), 1);
}

}  // namespace
}  // namespace waymark::internal
