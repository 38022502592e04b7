#include <waymark/core/units.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>

#include <waymark/core/error.h>

namespace waymark {

double parse_length_m(std::string_view text) {
  const std::string original(text);
  const auto fail = [&](const std::string& why) {
    return InvalidArgument("length '" + original + "': " + why +
                           " (write it with a unit, e.g. 28mm, 2.8cm or 0.028m)");
  };
  double value = 0;
  const char* begin = text.data();
  const char* end = text.data() + text.size();
  const auto [number_end, ec] = std::from_chars(begin, end, value);
  if (ec == std::errc::result_out_of_range) throw fail("the number is out of range");
  if (ec != std::errc() || number_end == begin) throw fail("no number");
  const std::string_view unit(number_end, static_cast<std::size_t>(end - number_end));
  double metres_per_unit = 0;
  if (unit == "mm") {
    metres_per_unit = 1e-3;
  } else if (unit == "cm") {
    metres_per_unit = 1e-2;
  } else if (unit == "m") {
    metres_per_unit = 1;
  } else if (unit == "in") {
    metres_per_unit = 0.0254;
  } else if (unit.empty()) {
    throw fail("no unit");
  } else {
    throw fail("unknown unit '" + std::string(unit) + "'");
  }
  const double metres = value * metres_per_unit;
  if (!(metres > 0) || !std::isfinite(metres)) throw fail("must be positive");
  return metres;
}

std::string format_length(double length_m) {
  char buffer[64];
  if (std::abs(length_m) < 1.0) {
    std::snprintf(buffer, sizeof buffer, "%gmm", length_m * 1e3);
  } else {
    std::snprintf(buffer, sizeof buffer, "%gm", length_m);
  }
  return buffer;
}

}  // namespace waymark
