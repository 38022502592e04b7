#pragma once
// Lengths as a person types them. The library works in metres; the CLI and the YAML files
// accept a length only with its unit, because "28" is 28 mm to one user and 28 cm to another.

#include <string>
#include <string_view>

namespace waymark {

// "28mm", "2.8cm", "0.028m", "1.1in" -> metres. Throws InvalidArgument naming the text when
// the number or the unit is missing or the length is not positive.
double parse_length_m(std::string_view text);

// A length in the unit a person would write it in: 0.028 -> "28mm", 1.5 -> "1.5m".
std::string format_length(double length_m);

}  // namespace waymark
