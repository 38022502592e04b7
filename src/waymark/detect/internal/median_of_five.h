#pragma once
// The median of five values by a min/max network, for the side refinement's sliding windows of
// five profiles, where it runs several times per profile: no branches to mispredict, where an
// insertion sort cost about a tenth of a side's measurement.

#include <algorithm>

namespace waymark::internal {

// Of the pairs (v0, v1) and (v2, v3), the lower of the two minima has three values at least as
// large and the higher of the two maxima three at most as large: dropping both leaves the median
// of the five as the median of the remaining three.
inline double median_of_five(const double* v) {
  const double low = std::max(std::min(v[0], v[1]), std::min(v[2], v[3]));
  const double high = std::min(std::max(v[0], v[1]), std::max(v[2], v[3]));
  return std::max(std::min(low, high), std::min(std::max(low, high), v[4]));
}

}  // namespace waymark::internal
