#include <waymark/sim/target_print_from_spec.h>

#include <string>

#include <waymark/boards/target_spec.h>
#include <waymark/core/error.h>
#include <waymark/markers/marker_print.h>
#include <waymark/markers/marker_spec.h>

namespace waymark {

TargetPrint target_print_from_spec(std::string_view spec) {
  if (spec.starts_with("checkerboard:")) {
    return parse_checkerboard_spec(spec).print(kCheckerboardPrintPxPerSquare);
  }
  if (spec.starts_with("marker:")) {
    const MarkerSpec marker = parse_marker_spec(spec);
    return print_marker(*marker.family, marker.id, marker.side_m, kMarkerPrintPxPerCell);
  }
  throw InvalidArgument("unknown target '" + std::string(spec) +
                        "'; known targets: checkerboard:COLSxROWS:SQUARE (e.g. "
                        "checkerboard:9x6:25mm), marker:FAMILY:ID:SIDE (e.g. "
                        "marker:apriltag_36h11:0:80mm)");
}

}  // namespace waymark
