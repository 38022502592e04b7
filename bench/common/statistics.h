#pragma once
// The few numbers every benchmark report prints.

#include <string>
#include <vector>

#include <waymark/core/statistics.h>

namespace waymark::bench {

using waymark::median;  // the reports' medians: the middle value, of an even count the mean of two

// `value` with `digits` decimals, or "-" for NaN (a cell that has no number).
std::string fixed(double value, int digits);

}  // namespace waymark::bench
