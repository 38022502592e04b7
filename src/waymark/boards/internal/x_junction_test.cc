#include <waymark/boards/internal/x_junction.h>

#include <cstdint>
#include <initializer_list>

#include <gtest/gtest.h>
#include <opencv2/core/mat.hpp>

namespace waymark::internal {
namespace {

constexpr int kSize = 41;
constexpr double kCentre = 20.5;  // between pixels: a junction of gap 0 has mid grey there
constexpr std::uint8_t kDark = 50;
constexpr std::uint8_t kLight = 200;

// Two dark squares, top-left and bottom-right of the centre, whose corners lie `gap_px` apart in
// x and in y with paper between them (a print whose squares do not meet at a point); gap 0 is a
// checkerboard's X-junction.
cv::Mat junction(double gap_px) {
  cv::Mat image(kSize, kSize, CV_8UC1);
  for (int y = 0; y < kSize; ++y) {
    for (int x = 0; x < kSize; ++x) {
      const double dx = x - kCentre, dy = y - kCentre;
      const bool dark =
          (dx < -0.5 * gap_px && dy < -0.5 * gap_px) || (dx > 0.5 * gap_px && dy > 0.5 * gap_px);
      image.at<std::uint8_t>(y, x) = dark ? kDark : kLight;
    }
  }
  return image;
}

TEST(XJunction, ARingAloneAcceptsSquaresThatDoNotMeet) {
  const Eigen::Vector2d centre(kCentre, kCentre);
  const cv::Mat apart = junction(3);
  // The centre is paper: the thin-line rule refuses it, the ring's tests alone do not.
  EXPECT_FALSE(classify_x_junction(view_of(apart), centre, 6, 20));
  EXPECT_TRUE(classify_x_junction_ring(view_of(apart), centre, 6, 20));
  const cv::Mat meeting = junction(0);
  EXPECT_TRUE(classify_x_junction(view_of(meeting), centre, 6, 20));
  EXPECT_TRUE(classify_x_junction_ring(view_of(meeting), centre, 6, 20));
}

TEST(XJunction, ARingAloneStillRefusesEdgesCornersAndFlatPaper) {
  const Eigen::Vector2d centre(kCentre, kCentre);
  cv::Mat edge(kSize, kSize, CV_8UC1, cv::Scalar(kLight));
  edge.colRange(0, 21).setTo(kDark);
  cv::Mat l_corner(kSize, kSize, CV_8UC1, cv::Scalar(kLight));
  l_corner(cv::Rect(0, 0, 21, 21)).setTo(kDark);
  const cv::Mat flat(kSize, kSize, CV_8UC1, cv::Scalar(kLight));
  for (const cv::Mat* image : std::initializer_list<const cv::Mat*>{&edge, &l_corner, &flat}) {
    EXPECT_FALSE(classify_x_junction_ring(view_of(*image), centre, 6, 20));
  }
  // And a junction fainter than asked for.
  EXPECT_FALSE(classify_x_junction_ring(view_of(junction(0)), centre, 6, kLight - kDark + 1));
}

}  // namespace
}  // namespace waymark::internal
