#include <waymark/boards/target_spec.h>

#include <charconv>
#include <string>
#include <vector>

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

constexpr std::string_view kCharucoForm =
    "charuco:COLSxROWS:SQUARE:MARKER:FAMILY with COLSxROWS the squares and SQUARE, MARKER their "
    "sides with a unit, e.g. charuco:5x7:40mm:20mm:aruco_6x6_250";
constexpr std::string_view kGridForm =
    "grid:COLSxROWS:MARKER:GAP:FAMILY with COLSxROWS the markers and MARKER, GAP the marker side "
    "and the white between markers with a unit, e.g. grid:5x7:40mm:10mm:aruco_6x6_250";

std::vector<std::string_view> split_fields(std::string_view text) {
  std::vector<std::string_view> fields;
  for (std::size_t start = 0;;) {
    const std::size_t end = text.find(':', start);
    fields.push_back(text.substr(start, end - start));
    if (end == std::string_view::npos) return fields;
    start = end + 1;
  }
}

// The fields of a board spec after its kind: COLSxROWS, two lengths, the family.
struct BoardFields {
  int cols = 0;
  int rows = 0;
  double first_m = 0;
  double second_m = 0;
  std::string family;
};

BoardFields parse_board_fields(std::string_view text) {
  const std::vector<std::string_view> fields = split_fields(text);
  if (fields.size() != 5) {
    throw InvalidArgument("it has " + std::to_string(fields.size()) + " fields, not 5");
  }
  const std::size_t x = fields[1].find('x');
  if (x == std::string_view::npos) throw InvalidArgument("the grid must be COLSxROWS");
  BoardFields parsed;
  const auto count = [&](std::string_view field) {
    int value = 0;
    const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
    if (ec != std::errc() || end != field.data() + field.size()) {
      throw InvalidArgument("'" + std::string(field) + "' is not a whole number");
    }
    return value;
  };
  parsed.cols = count(fields[1].substr(0, x));
  parsed.rows = count(fields[1].substr(x + 1));
  parsed.first_m = parse_length_m(fields[2]);
  parsed.second_m = parse_length_m(fields[3]);
  parsed.family = std::string(fields[4]);
  return parsed;
}

}  // namespace

bool is_board_spec(std::string_view text) {
  return text.starts_with("charuco:") || text.starts_with("grid:");
}

BoardSpec parse_board_spec(std::string_view text) {
  const bool charuco = text.starts_with("charuco:");
  const std::string_view form = charuco ? kCharucoForm : kGridForm;
  try {
    if (!is_board_spec(text)) throw InvalidArgument("not a board of markers");
    const BoardFields fields = parse_board_fields(text);
    if (charuco) {
      const CharucoBoardSpec board{fields.cols, fields.rows, fields.first_m, fields.second_m,
                                   fields.family};
      board.validate();
      return board;
    }
    const GridBoardSpec board{fields.cols, fields.rows, fields.first_m, fields.second_m,
                              fields.family};
    board.validate();
    return board;
  } catch (const InvalidArgument& e) {
    throw InvalidArgument("target '" + std::string(text) + "': " + e.what() + "; expected " +
                          std::string(form));
  }
}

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
