#include <waymark/detect/internal/line_fit.h>

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include <waymark/markers/test_rng_test.h>

namespace waymark::internal {
namespace {

// The straightforward reference: the scatter matrix's eigenvector of the smaller eigenvalue,
// from Eigen's iterative solver.
Eigen::Vector2d reference_normal(const std::vector<Eigen::Vector2d>& points) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const Eigen::Vector2d& p : points) scatter += (p - mean) * (p - mean).transpose();
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(scatter).eigenvectors().col(0);
}

TEST(FitLine, AgreesWithTheEigensolverOnNoisyLinesInEveryDirection) {
  auto rng = testing::test_rng();
  std::uniform_real_distribution<double> angle(0, 2 * M_PI);
  std::uniform_real_distribution<double> position(0, 1920);
  std::normal_distribution<double> noise(0, 0.3);
  for (int trial = 0; trial < 2000; ++trial) {
    // Every fourth line exactly axis-aligned, where one closed form of the eigenvector is the
    // difference of nearly equal numbers.
    const double a = trial % 4 == 0 ? (trial / 4 % 4) * M_PI / 2 : angle(rng);
    const Eigen::Vector2d direction(std::cos(a), std::sin(a));
    const Eigen::Vector2d start(position(rng), position(rng));
    const double sigma = trial % 3 == 0 ? 0.0 : 1.0;  // exact points too
    std::vector<Eigen::Vector2d> points;
    for (int i = 0; i < 3 + trial % 40; ++i) {
      const Eigen::Vector2d normal(-direction.y(), direction.x());
      points.push_back(start + (2.5 * i) * direction + sigma * noise(rng) * normal);
    }
    const std::optional<Line2> line = fit_line(points);
    ASSERT_TRUE(line) << trial;
    const Eigen::Vector2d expected = reference_normal(points);
    EXPECT_NEAR(line->normal.norm(), 1, 1e-12);
    // The eigenvector's sign is arbitrary; the line is the same either way.
    EXPECT_NEAR(std::abs(line->normal.dot(expected)), 1, 1e-12) << trial;
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const Eigen::Vector2d& p : points) mean += p;
    mean /= static_cast<double>(points.size());
    for (const Eigen::Vector2d& p : points) {
      EXPECT_NEAR(std::abs(line->signed_distance(p)), std::abs(expected.dot(p - mean)), 1e-9);
    }
  }
}

TEST(FitLine, NeedsTwoDistinctPoints) {
  EXPECT_FALSE(fit_line(std::vector<Eigen::Vector2d>{}));
  EXPECT_FALSE(fit_line(std::vector<Eigen::Vector2d>{{3, 4}}));
  EXPECT_FALSE(fit_line(std::vector<Eigen::Vector2d>{{3, 4}, {3, 4}, {3, 4}}));
  const std::optional<Line2> line = fit_line(std::vector<Eigen::Vector2d>{{3, 4}, {5, 4}});
  ASSERT_TRUE(line);
  EXPECT_NEAR(std::abs(line->normal.y()), 1, 1e-15);
  EXPECT_NEAR(line->signed_distance({10, 4}), 0, 1e-12);
}

TEST(FitLine, GivesAUnitNormalThroughTheMeanWhenNoDirectionStandsOut) {
  // The four corners of a square spread equally every way: any line through the centre fits.
  const std::optional<Line2> line =
      fit_line(std::vector<Eigen::Vector2d>{{0, 0}, {2, 0}, {2, 2}, {0, 2}});
  ASSERT_TRUE(line);
  EXPECT_NEAR(line->normal.norm(), 1, 1e-15);
  EXPECT_NEAR(line->signed_distance({1, 1}), 0, 1e-12);
}

}  // namespace
}  // namespace waymark::internal
