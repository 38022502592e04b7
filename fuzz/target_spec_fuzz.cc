// Target specs, the text after --target and a scene file's `spec:` (boards/target_spec.h with
// the charuco: and grid: boards, markers/marker_spec.h): the input is the spec text. Each parser
// must return a target or throw waymark::Error. A marker spec that parses must parse again from its
// describe() to the same marker (a family spec, marker:FAMILY:SIDE, to the same family), since
// records and messages quote that text for the user to paste back. Every spec is also printed
// (sim/target_print_from_spec.h), as `waymark render` does. The text is also read as a board file
// (sim/board_file.h: the YAML form of a board spec), which must give a valid board whose spec
// string parses back to it, or throw waymark::Error.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include <waymark/boards/target_spec.h>
#include <waymark/core/error.h>
#include <waymark/markers/marker_spec.h>
#include <waymark/sim/board_file.h>
#include <waymark/sim/target_print_from_spec.h>

#include "fuzz_check.h"

namespace {

void parse_checkerboard(std::string_view text) {
  try {
    const waymark::Checkerboard board = waymark::parse_checkerboard_spec(text);
    waymark::fuzz::check(board.square_m() > 0 && std::isfinite(board.square_m()),
                         "a checkerboard's square is a positive length");
  } catch (const waymark::Error&) {
  }
}

void parse_board(std::string_view text) {
  try {
    const waymark::BoardSpec board = waymark::parse_board_spec(text);
    waymark::fuzz::check(!waymark::marker_corners_in_board(board).empty(),
                         "a board that parses has markers");
  } catch (const waymark::Error&) {
  }
}

void parse_board_file(std::string_view text) {
  waymark::BoardSpec board;
  try {
    board = waymark::parse_board_yaml(std::string(text), "fuzz.yaml");
  } catch (const waymark::Error&) {
    return;
  }
  waymark::fuzz::check(!waymark::marker_corners_in_board(board).empty(),
                       "a board file that parses has markers");
  // Lengths in the spec string keep 6 digits; a board of extreme ratios may round invalid, which
  // must then be an Error, not a crash.
  try {
    const waymark::BoardSpec again = waymark::parse_board_spec(waymark::board_spec_text(board));
    waymark::fuzz::check(again.index() == board.index() &&
                             waymark::board_family(again) == waymark::board_family(board),
                         "a board file's spec string parses back to the same kind and family");
  } catch (const waymark::Error&) {
  }
}

void parse_marker(std::string_view text) {
  waymark::MarkerSpec spec;
  try {
    spec = waymark::parse_marker_spec(text);
  } catch (const waymark::Error&) {
    return;
  }
  waymark::fuzz::check(spec.side_m > 0 && std::isfinite(spec.side_m),
                       "a marker's side is a positive length");
  const waymark::MarkerSpec again = waymark::parse_marker_spec(spec.describe());
  waymark::fuzz::check(
      again.family == spec.family && again.id == spec.id && again.side_form == spec.side_form,
      "describe() parses back to the same marker");
}

void parse_marker_family(std::string_view text) {
  waymark::MarkerFamilySpec spec;
  try {
    spec = waymark::parse_marker_family_spec(text);
  } catch (const waymark::Error&) {
    return;
  }
  waymark::fuzz::check(spec.side_m > 0 && std::isfinite(spec.side_m),
                       "a marker family's side is a positive length");
  const waymark::MarkerFamilySpec again = waymark::parse_marker_family_spec(spec.describe());
  waymark::fuzz::check(again.family == spec.family && again.side_form == spec.side_form,
                       "describe() parses back to the same family spec");
}

void print_target(std::string_view text) {
  try {
    waymark::target_print_from_spec(text);
  } catch (const waymark::Error&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  parse_checkerboard(text);
  parse_board(text);
  parse_board_file(text);
  parse_marker(text);
  parse_marker_family(text);
  print_target(text);
  return 0;
}
