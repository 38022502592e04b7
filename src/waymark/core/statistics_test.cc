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

}  // namespace
}  // namespace waymark
