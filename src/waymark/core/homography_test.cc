#include <waymark/core/homography.h>

#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

namespace waymark {
namespace {

using Quad = std::array<Eigen::Vector2d, 4>;

TEST(Homography, MapsTheFourPointsAndAgreesWithOpenCvInBetween) {
  const Quad square = {Eigen::Vector2d(0, 0), Eigen::Vector2d(8, 0), Eigen::Vector2d(8, 8),
                       Eigen::Vector2d(0, 8)};
  const Quad seen = {Eigen::Vector2d(101.5, 40.25), Eigen::Vector2d(180.0, 55.0),
                     Eigen::Vector2d(170.75, 130.5), Eigen::Vector2d(95.0, 120.0)};
  const std::optional<Homography> h = Homography::from_points(square, seen);
  ASSERT_TRUE(h);
  for (int k = 0; k < 4; ++k) EXPECT_LT((h->map(square[k]) - seen[k]).norm(), 1e-9) << k;

  std::vector<cv::Point2f> from, to;
  for (int k = 0; k < 4; ++k) {
    from.emplace_back(static_cast<float>(square[k].x()), static_cast<float>(square[k].y()));
    to.emplace_back(static_cast<float>(seen[k].x()), static_cast<float>(seen[k].y()));
  }
  const cv::Mat reference = cv::getPerspectiveTransform(from, to);
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(4, 4), Eigen::Vector2d(1, 7.5)}) {
    const cv::Mat q = reference * (cv::Mat_<double>(3, 1) << p.x(), p.y(), 1);
    const Eigen::Vector2d expected(q.at<double>(0) / q.at<double>(2),
                                   q.at<double>(1) / q.at<double>(2));
    EXPECT_LT((h->map(p) - expected).norm(), 1e-4) << p.transpose();
  }
}

TEST(Homography, MapsTheSquareOfItsGridToTheQuadItWasMadeFromAtAnyScale) {
  const Quad square = {Eigen::Vector2d(0, 0), Eigen::Vector2d(10, 0), Eigen::Vector2d(10, 10),
                       Eigen::Vector2d(0, 10)};
  const Quad seen = {Eigen::Vector2d(12.5, 30.0), Eigen::Vector2d(40.0, 28.0),
                     Eigen::Vector2d(44.0, 61.0), Eigen::Vector2d(9.0, 55.5)};
  const std::optional<Homography> h = Homography::from_points(square, seen);
  ASSERT_TRUE(h);
  const Homography scaled(-3.0 * h->matrix());
  const Quad mapped = scaled.map_square(10);
  for (std::size_t k = 0; k < 4; ++k) EXPECT_LT((mapped[k] - seen[k]).norm(), 1e-9) << k;
}

TEST(Homography, ThreePointsOnALineHaveNone) {
  const Quad square = {Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0), Eigen::Vector2d(1, 1),
                       Eigen::Vector2d(0, 1)};
  const Quad collapsed = {Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1), Eigen::Vector2d(2, 2),
                          Eigen::Vector2d(3, 3)};
  EXPECT_FALSE(Homography::from_points(square, collapsed));
}

}  // namespace
}  // namespace waymark
