#include <waymark/detect/internal/median_of_five.h>

#include <algorithm>
#include <array>

#include <gtest/gtest.h>

namespace waymark::internal {
namespace {

TEST(MedianOfFive, IsTheMiddleOfTheSortedValuesInEveryOrderAndWithTies) {
  // Every order of distinct values, of values with a tie, and of values with three and four equal.
  const std::array<std::array<double, 5>, 5> sets = {{{1, 2, 3, 4, 5},
                                                      {-7.5, 0.25, 0.25, 9, 12},
                                                      {3, 3, 3, 1, 8},
                                                      {2, 2, 2, 2, -1},
                                                      {4, 4, 4, 4, 4}}};
  for (std::array<double, 5> values : sets) {
    std::sort(values.begin(), values.end());
    const double expected = values[2];
    do {
      EXPECT_EQ(median_of_five(values.data()), expected)
          << values[0] << " " << values[1] << " " << values[2] << " " << values[3] << " "
          << values[4];
    } while (std::next_permutation(values.begin(), values.end()));
  }
}

}  // namespace
}  // namespace waymark::internal
