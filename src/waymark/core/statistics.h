#pragma once
// Summary statistics worded once for every module.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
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

// The upper median: the middle value, of an even count the larger of the middle two, so it is
// always one of the values (a grey that was sampled, an error that was measured); NaN for none.
// The values are copied into `scratch` and partly sorted there, so that a caller in a hot loop
// reuses one buffer instead of allocating.
inline double upper_median(std::span<const double> values, std::vector<double>& scratch) {
  if (values.empty()) return std::nan("");
  scratch.assign(values.begin(), values.end());
  const auto mid = scratch.begin() + static_cast<std::ptrdiff_t>(scratch.size() / 2);
  std::nth_element(scratch.begin(), mid, scratch.end());
  return *mid;
}

inline double upper_median(std::span<const double> values) {
  std::vector<double> scratch;
  return upper_median(values, scratch);
}

}  // namespace waymark
