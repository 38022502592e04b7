#pragma once
// Lengths as a person types them. The library works in metres; the CLI and the YAML files
// accept a length only with its unit, because "28" is 28 mm to one user and 28 cm to another.

#include <numbers>
#include <string>
#include <string_view>

namespace waymark {

// Angles: the library works in radians; people, files and reports in degrees.
constexpr double deg_to_rad(double deg) { return deg * std::numbers::pi / 180.0; }
constexpr double rad_to_deg(double rad) { return rad * 180.0 / std::numbers::pi; }

// "28mm", "2.8cm", "0.028m", "1.1in" -> metres. Throws InvalidArgument naming the text when
// the number or the unit is missing or the length is not positive.
double parse_length_m(std::string_view text);

// A length in the unit a person would write it in: 0.028 -> "28mm", 1.5 -> "1.5m".
std::string format_length(double length_m);

}  // namespace waymark
