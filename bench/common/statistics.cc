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

}  // namespace waymark::bench
