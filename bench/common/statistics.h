#pragma once
// The few numbers every benchmark report prints.

#include <string>
#include <vector>

#include <waymark/core/statistics.h>

namespace waymark::bench {

using waymark::median;  // the reports' medians: the middle value, of an even count the mean of two

// The arithmetic mean, NaN for no values.
double mean(const std::vector<double>& values);

// The q-quantile (q in [0, 1]) by linear interpolation between the order statistics (the
// "type 7" of R and NumPy's default), NaN for no values: the 95th percentile of pose errors.
double quantile(std::vector<double> values, double q);

// `value` with `digits` decimals, or "-" for NaN (a cell that has no number).
std::string fixed(double value, int digits);

}  // namespace waymark::bench
