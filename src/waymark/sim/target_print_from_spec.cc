#include <waymark/sim/target_print_from_spec.h>

#include <string>

#include <waymark/boards/target_spec.h>
#include <waymark/core/error.h>

namespace waymark {

TargetPrint target_print_from_spec(std::string_view spec) {
  if (spec.starts_with("checkerboard:")) {
    return parse_checkerboard_spec(spec).print(kCheckerboardPrintPxPerSquare);
  }
  throw InvalidArgument("unknown target '" + std::string(spec) +
                        "'; known targets: checkerboard:COLSxROWS:SQUARE (e.g. "
                        "checkerboard:9x6:25mm)");
}

}  // namespace waymark
