#pragma once
// A printable page (vector_page.h) of one or several markers of a family, at exact size.
//
// Layout. Every marker gets a slot: its printed square of side_m (the marker size, family.h),
// the white quiet zone around it, then a band of kLabelBandM holding its label ("aruco_4x4_50
// id 7, 50mm"; the size as marker_size_text() words it) below the quiet zone, so the label never
// intrudes on the paper the detector needs.
// Slots are as wide as the quiet zone square or the widest label, whichever is more, and are
// packed edge to edge in a grid, row by row in the order of the ids: two neighbours are
// separated by both their quiet zones, which therefore never overlap. On fit paper the grid is as
// square as possible (ceil(sqrt(n)) columns) and the page is exactly the grid; on a4 or letter the
// grid takes as many columns as fit, portrait first, and is centred on the page.

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <waymark/markers/family.h>
#include <waymark/markers/marker_print.h>
#include <waymark/print/vector_page.h>

namespace waymark {

struct MarkerSheetOptions {
  // Side of every printed square, metres (the marker size). Required: no default suits all uses.
  double side_m = 0;
  // White paper around each printed square, in cells of the marker (marker_print.h explains the
  // default of one cell). Raise it for cluttered backgrounds or detectors that want more.
  double quiet_zone_cells = kDefaultQuietZoneCells;
  // Paper to lay the sheet on (parse_paper: fit, a4, letter). Default: fit.
  Paper paper = Paper{"fit", 0, 0};

  // Throws InvalidArgument unless side_m is positive and quiet_zone_cells is zero or positive.
  void validate() const;
};

// Where one marker landed: its id and the top-left corner of its printed square on the page
// (page coordinates, metres, y down).
struct PlacedMarker {
  int id = 0;
  double left_m = 0;
  double top_m = 0;
};

struct MarkerSheet {
  VectorPage page;
  std::vector<PlacedMarker> markers;  // in the order of the ids given
};

// Lays out the markers `ids` of `family` (an id may repeat, to print spares). Each cell of a
// printed square is inked when MarkerFamily::is_white() says it is not white. Throws
// InvalidArgument for no ids, an id out of the family's range (naming its id count), invalid
// options, or a sheet that does not fit the paper.
MarkerSheet marker_sheet(const MarkerFamily& family, std::span<const int> ids,
                         const MarkerSheetOptions& options);

// The marker size as the sheet's labels and `waymark print` state it. Where the border square is
// the printed square (ArUco, classic AprilTag) the one length, "50mm"; for the reversed-border
// families both, "90mm (AprilTag size 50mm)" for apriltag_41h12 printed with `side_m` 0.09, so
// whoever measures the tag AprilTag's way reads the number they expect beside the one waymark
// means (short, so that labels do not widen the slots of small markers). Throws InvalidArgument
// unless side_m is positive and finite.
std::string marker_size_text(const MarkerFamily& family, double side_m);

// Parses an id list as typed on the command line: comma-separated ids and inclusive ranges,
// e.g. "0-5" or "0,3,7-9", in the order written. Throws InvalidArgument naming the text for an
// empty list or item, something that is not a whole number or range, a range that runs backwards,
// an id listed twice, or an id outside the family's range (with the family's id count).
std::vector<int> parse_id_list(std::string_view text, const MarkerFamily& family);

}  // namespace waymark
