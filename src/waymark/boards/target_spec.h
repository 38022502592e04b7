#pragma once
// Targets as a person writes them on the command line and in scene files:
//   checkerboard:COLSxROWS:SQUARE    e.g. checkerboard:9x6:25mm  (inner corners, square side)

#include <string_view>

#include <waymark/boards/checkerboard.h>

namespace waymark {

// Throws InvalidArgument with the expected form when the text is not a checkerboard spec.
Checkerboard parse_checkerboard_spec(std::string_view text);

}  // namespace waymark
