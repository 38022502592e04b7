#pragma once
// Board files: a board of markers (boards/marker_board.h) as YAML, holding what its spec string
// holds (boards/target_spec.h), for `--target board.yaml` wherever a board spec is taken
// (waymark pose and print, a scene file's target spec). examples/boards/ holds examples (the tests
// load them) and README.md there repeats this schema.
//
// Schema (lengths in metres, as in every file waymark defines, with _m names; every field
// REQUIRED unless marked; an unknown field, or one of the other type's, is an error, so a typo
// cannot silently fall back to a default):
//
//   type: grid                 charuco (a checkerboard with markers in its white squares) or
//                              grid (markers in a grid), OpenCV 4.6's layouts
//   cols: 3                    squares (charuco) or markers (grid) per row
//   rows: 2                    squares (charuco) or markers (grid) per column
//   square_m: 0.04             charuco only: the side of a square
//   marker_m: 0.05             the side of each marker's printed square (the marker size)
//   gap_m: 0.0675              grid only: the white between neighbouring markers
//   family: apriltag_36h11     a family name (markers/family.h's grammar)
//
// Marker ids run from 0, as in the spec strings and in OpenCV's boards.
// Errors are FormatError "FILE:LINE: FIELD: what is wrong", the line that of the offending value:
// a missing or unknown field, an unknown type (naming both), a length written with a unit ("40mm":
// lengths here are numbers in metres), a count that is not a whole number, and whatever the
// board's validate() refuses (too few markers, a marker not smaller than its square, an unknown
// family or one with too few ids), that last at the line of `type`.

#include <filesystem>
#include <string>

#include <waymark/boards/marker_board.h>

namespace waymark {

// True when `target` names a file (ends in .yaml or .yml, any case), as --target's board and map
// files do, rather than a spec string.
bool is_yaml_target(const std::string& target);

// True when the file is a YAML map with a `type` key: a board file, not a marker map (whose top
// level holds `markers`). False for a file that cannot be read or parsed, so that the map reader
// reports what is wrong with it.
bool is_board_file(const std::filesystem::path& path);

// Reads a board file. Throws IoError when it cannot be read and FormatError as above.
BoardSpec load_board_file(const std::filesystem::path& path);

// The same from YAML text; `file_name` names it in errors.
BoardSpec parse_board_yaml(const std::string& yaml, const std::string& file_name);

// The spec string of the board (boards/target_spec.h), its lengths in mm: what records echo and a
// user may paste back; parse_board_spec() gives the same board to the spec's rounding to 1 um.
std::string board_spec_text(const BoardSpec& board);

}  // namespace waymark
