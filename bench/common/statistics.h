#pragma once
// The few numbers every benchmark report prints.

#include <string>
#include <vector>

namespace waymark::bench {

// The median (the mean of the middle two for an even count); NaN for no values.
double median(std::vector<double> values);

// `value` with `digits` decimals, or "-" for NaN (a cell that has no number).
std::string fixed(double value, int digits);

}  // namespace waymark::bench
