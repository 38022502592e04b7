#pragma once
// A single marker as a person writes it on the command line and in scene files:
//   marker:FAMILY:ID:SIDE    e.g. marker:apriltag_36h11:0:80mm
// FAMILY is a name of family.h, ID a whole number in the family's range, SIDE the printed
// square's side with a unit (the marker size, family.h).

#include <string>
#include <string_view>

#include <waymark/markers/family.h>

namespace waymark {

struct MarkerSpec {
  const MarkerFamily* family = nullptr;  // one of marker_family()'s families
  int id = 0;
  double side_m = 0;  // side of the printed square, metres

  // The spec text, e.g. "marker:apriltag_36h11:0:80mm".
  std::string describe() const;
};

// Throws InvalidArgument naming the text and the expected form when it is not a marker spec, with
// the known families for an unknown one and the id range for an id out of range.
MarkerSpec parse_marker_spec(std::string_view text);

}  // namespace waymark
