#include <waymark/core/statistics.h>

#include <cmath>

#include <gtest/gtest.h>

namespace waymark {
namespace {

TEST(Median, MiddleValueOrMeanOfTheMiddleTwo) {
  EXPECT_EQ(median({3.0}), 3.0);
  EXPECT_EQ(median({5.0, 1.0, 3.0}), 3.0);
  EXPECT_EQ(median({4.0, 1.0, 3.0, 10.0}), 3.5);
  EXPECT_EQ(median({2.0, 2.0, 7.0, 7.0}), 4.5);
  EXPECT_EQ(median({-1.0, -1.0}), -1.0);
  EXPECT_TRUE(std::isnan(median({})));
}

TEST(UpperMedian, MiddleValueOrTheLargerOfTheMiddleTwo) {
  EXPECT_EQ(upper_median(std::vector<double>{3.0}), 3.0);
  EXPECT_EQ(upper_median(std::vector<double>{5.0, 1.0, 3.0}), 3.0);
  EXPECT_EQ(upper_median(std::vector<double>{4.0, 1.0, 3.0, 10.0}), 4.0);
  EXPECT_EQ(upper_median(std::vector<double>{-1.0, -2.0}), -1.0);
  EXPECT_TRUE(std::isnan(upper_median(std::vector<double>{})));
}

TEST(UpperMedian, LeavesTheValuesAndReusesTheScratch) {
  const std::vector<double> values = {9.0, 2.0, 7.0, 4.0, 5.0};
  std::vector<double> scratch = {100.0, 200.0};
  EXPECT_EQ(upper_median(values, scratch), 5.0);
  EXPECT_EQ(values, (std::vector<double>{9.0, 2.0, 7.0, 4.0, 5.0}));
  EXPECT_EQ(scratch.size(), values.size());
}

}  // namespace
}  // namespace waymark
