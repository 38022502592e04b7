#pragma once
// A single marker as a person writes it on the command line and in scene files:
//   marker:FAMILY:ID:SIDE    e.g. marker:apriltag_36h11:0:80mm
// and every marker of a family, all printed at one size (waymark pose):
//   marker:FAMILY:SIDE       e.g. marker:apriltag_36h11:80mm
// FAMILY is a name of family.h, ID a whole number in the family's range, SIDE a length with a unit
// in one of three forms:
//   80mm, printed=80mm   the printed square's side (the marker size, family.h)
//   border=50mm          the border square's side, the tag size of AprilTag 3 (and ViSP)
// The two squares are the same for ArUco, classic AprilTag and ARTag. They differ for the
// reversed-border families (apriltag_41h12, _52h13, _circle21h7, _circle49h12, _custom48h12), whose
// printed square includes the data ring outside the black border:
// marker:apriltag_41h12:0:border=50mm is the same 90 mm marker as marker:apriltag_41h12:0:90mm.
// That 50 mm given as a plain SIDE would make every distance to the tag 5/9 of the true one;
// border= says which square was measured.

#include <string>
#include <string_view>

#include <waymark/markers/family.h>

namespace waymark {

// How a spec's SIDE was written. Only describe() needs it: side_m is the printed square's side
// whichever form the text used.
enum class MarkerSideForm {
  kPlain,    // 80mm
  kPrinted,  // printed=80mm
  kBorder,   // border=50mm
};

struct MarkerSpec {
  const MarkerFamily* family = nullptr;  // one of marker_family()'s families
  int id = 0;
  double side_m = 0;  // side of the printed square, metres
  MarkerSideForm side_form = MarkerSideForm::kPlain;

  // The spec text in the form it was written, e.g. "marker:apriltag_36h11:0:80mm" or
  // "marker:apriltag_41h12:0:border=50mm".
  std::string describe() const;
};

// Throws InvalidArgument naming the text and the expected forms when it is not a marker spec, with
// the known families for an unknown one and the id range for an id out of range.
MarkerSpec parse_marker_spec(std::string_view text);

// Every marker of one family, each with the printed side side_m.
struct MarkerFamilySpec {
  const MarkerFamily* family = nullptr;  // one of marker_family()'s families
  double side_m = 0;                     // side of the printed square, metres
  MarkerSideForm side_form = MarkerSideForm::kPlain;

  // The spec text in the form it was written, e.g. "marker:apriltag_41h12:border=50mm".
  std::string describe() const;
};

// marker:FAMILY:SIDE, SIDE in the three forms above. Throws InvalidArgument as parse_marker_spec
// does, and for a spec with an id, which names the form this one takes.
MarkerFamilySpec parse_marker_family_spec(std::string_view text);

}  // namespace waymark
