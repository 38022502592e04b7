#include <waymark/boards/target_spec.h>

#include <charconv>
#include <string>

#include <waymark/core/error.h>
#include <waymark/core/units.h>

namespace waymark {
namespace {

constexpr std::string_view kCheckerboardForm =
    "checkerboard:COLSxROWS:SQUARE with COLSxROWS the inner corners and SQUARE the side with a "
    "unit, e.g. checkerboard:9x6:25mm";

int parse_count(std::string_view text, const std::string& spec) {
  int value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size()) {
    throw InvalidArgument("target '" + spec + "': '" + std::string(text) +
                          "' is not a whole number; expected " + std::string(kCheckerboardForm));
  }
  return value;
}

}  // namespace

Checkerboard parse_checkerboard_spec(std::string_view text) {
  const std::string spec(text);
  const auto bad = [&](const std::string& why) {
    return InvalidArgument("target '" + spec + "': " + why + "; expected " +
                           std::string(kCheckerboardForm));
  };
  const std::size_t first = text.find(':');
  if (first == std::string_view::npos || text.substr(0, first) != "checkerboard") {
    throw bad("not a checkerboard");
  }
  const std::size_t second = text.find(':', first + 1);
  if (second == std::string_view::npos) throw bad("the square side is missing");
  const std::string_view grid_text = text.substr(first + 1, second - first - 1);
  const std::size_t x = grid_text.find('x');
  if (x == std::string_view::npos) throw bad("the grid must be COLSxROWS");
  const CheckerboardGrid grid{parse_count(grid_text.substr(0, x), spec),
                              parse_count(grid_text.substr(x + 1), spec)};
  grid.validate();
  return Checkerboard(grid, parse_length_m(text.substr(second + 1)));
}

}  // namespace waymark
