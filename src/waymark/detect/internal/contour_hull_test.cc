#include <waymark/detect/internal/contour_hull.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include <waymark/detect/internal/blob_segmentation.h>

namespace waymark::internal {
namespace {

// The hull's vertices as points, turned to start at the smallest (y, x): the same polygon as
// cv::convexHull's whatever vertex each starts from, and whichever of a repeated point's indices
// each takes.
std::vector<cv::Point> canonical_vertices(const std::vector<cv::Point>& points,
                                          const std::vector<int>& hull) {
  std::vector<cv::Point> vertices;
  for (const int i : hull) vertices.push_back(points[static_cast<std::size_t>(i)]);
  const auto first = std::min_element(
      vertices.begin(), vertices.end(),
      [](const cv::Point& a, const cv::Point& b) { return a.y != b.y ? a.y < b.y : a.x < b.x; });
  std::rotate(vertices.begin(), first, vertices.end());
  return vertices;
}

void expect_same_as_opencv(const std::vector<cv::Point>& points, const std::string& what) {
  std::vector<int> expected;
  cv::convexHull(points, expected, false, false);
  std::vector<int> hull;
  contour_hull(points, hull);
  EXPECT_EQ(canonical_vertices(points, hull), canonical_vertices(points, expected)) << what;
  // A point taken twice would make fit_quad cut a zero-length run.
  std::vector<int> sorted = hull;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end()) << what;
}

// Any point set, in any order, with repeated points and whole rows or columns in line.
TEST(ContourHull, IsOpenCvsHullOfRandomPointSets) {
  std::mt19937 rng(20261215);
  for (int trial = 0; trial < 2000; ++trial) {
    const int span = 2 + static_cast<int>(rng() % 15);
    std::vector<cv::Point> points(1 + rng() % 40);
    for (cv::Point& p : points) {
      p = cv::Point(static_cast<int>(rng() % span), static_cast<int>(rng() % span));
    }
    expect_same_as_opencv(points, "trial " + std::to_string(trial));
  }
}

// The boundaries quad_candidates takes it for: traced blobs, squares among them.
TEST(ContourHull, IsOpenCvsHullOfTracedBoundaries) {
  std::mt19937 rng(20261216);
  cv::Mat mask(120, 160, CV_8UC1, cv::Scalar(0));
  for (int shape = 0; shape < 60; ++shape) {
    const cv::Point2f centre(static_cast<float>(rng() % 160), static_cast<float>(rng() % 120));
    const cv::Size2f size(static_cast<float>(3 + rng() % 30), static_cast<float>(3 + rng() % 30));
    const cv::RotatedRect rect(centre, size, static_cast<float>(rng() % 90));
    cv::Point2f corners[4];
    rect.points(corners);
    std::vector<cv::Point> polygon;
    for (const cv::Point2f& c : corners) polygon.emplace_back(cvRound(c.x), cvRound(c.y));
    cv::fillConvexPoly(mask, polygon, cv::Scalar(shape % 5 == 0 ? 0 : 255));
  }
  const BlobSegmentation segmentation(mask, true, true);
  ASSERT_GT(segmentation.blobs().size(), 20u);
  std::vector<cv::Point> boundary;
  for (std::size_t i = 0; i < segmentation.blobs().size(); ++i) {
    segmentation.trace_boundary(segmentation.blobs()[i], boundary);
    expect_same_as_opencv(boundary, "blob " + std::to_string(i));
  }
}

TEST(ContourHull, OfFewPointsIsThosePoints) {
  std::vector<int> hull;
  contour_hull(std::vector<cv::Point>{}, hull);
  EXPECT_TRUE(hull.empty());
  contour_hull(std::vector<cv::Point>{{3, 4}}, hull);
  EXPECT_EQ(hull, std::vector<int>({0}));
  contour_hull(std::vector<cv::Point>{{3, 4}, {3, 4}, {5, 4}}, hull);
  EXPECT_EQ(hull, std::vector<int>({0, 2}));
}

}  // namespace
}  // namespace waymark::internal
