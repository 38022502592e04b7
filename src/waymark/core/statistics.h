#pragma once
// Summary statistics worded once for every module.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace waymark {

// The median: the middle value, of an even count the mean of the middle two; NaN for none.
inline double median(std::vector<double> values) {
  if (values.empty()) return std::nan("");
  const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), mid, values.end());
  if (values.size() % 2 == 1) return *mid;
  // nth_element leaves the lower half before `mid`: its largest is the other middle value.
  return 0.5 * (*std::max_element(values.begin(), mid) + *mid);
}

}  // namespace waymark
