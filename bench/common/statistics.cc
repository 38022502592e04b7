#include "statistics.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace waymark::bench {

std::string fixed(double value, int digits) {
  if (std::isnan(value)) return "-";
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << value;
  return s.str();
}

double mean(const std::vector<double>& values) {
  if (values.empty()) return std::nan("");
  double sum = 0;
  for (double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return std::nan("");
  std::sort(values.begin(), values.end());
  const double position = std::clamp(q, 0.0, 1.0) * static_cast<double>(values.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  const double w = position - static_cast<double>(below);
  return (1 - w) * values[below] + w * values[above];
}

}  // namespace waymark::bench
