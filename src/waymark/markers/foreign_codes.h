#pragma once
// The markers of other families that a decoder of one family could take for its own.
//
// A detector finds a family's border square, samples the grid around it and looks the code up
// with some bit correction (code_lookup.h). Any marker whose border square has the same side in
// cells and the same polarity (dark inside, or light inside a dark ring) yields a quad the same
// way, and its cells, read in this family's order, give a code that may lie within the correction
// of one of this family's ids although the print is another family's: apriltag_36h11, the 6x6
// ArUco dictionaries, aruco_mip_36h12, apriltag_36h10 and artag all print a 6x6 data grid inside
// a one-cell black border, and 16 DICT_6X6_1000 codes lie within 36h11's 5-bit correction;
// apriltag_circle49h12 carries the rings and 3x3 centre of apriltag_41h12 and circle21h7 around a
// border square of the same size. The minimum distances of the families (min_hamming) say
// nothing about codes that other families were designed to make.
//
// ForeignCodes holds every such print of every other built-in family, in all four turns, as this
// family's sampler reads it from an ideal image: its data cells as a code in this family's bit
// order, and the colour it shows on each of this family's reference cells (family.h). A decoder
// refuses a reading that a foreign print explains at least as well as its own id does (counting
// both the data cells and the reference cells that differ), so a foreign marker is read as this
// family only when at least half of the cells that tell the two apart are misread. Prints that
// equal one of this family's own markers cell for cell (aruco_6x6_250 inside aruco_6x6_1000, two
// aruco_4x4 codes that are apriltag_16h5 codes) are the same marker, not foreign, and are left
// out. Black-bordered families are also read by each other's samplers at another scale (a 4x4
// ArUco marker's quad sampled as an 8-cell grid repeats rows and columns); such a print is only
// taken as a rival when it explains the cells strictly better, since a cell-centre sample alone
// cannot tell a marker from a pattern at another scale that happens to coincide with it.

#include <bitset>
#include <cstdint>
#include <optional>
#include <vector>

#include <waymark/markers/family.h>

namespace waymark {

// Colours seen on a family's reference cells: bit i set = reference_cells()[i] looks white.
using ReferenceColours = std::bitset<MarkerFamily::kMaxReferenceCells>;

// The colours `family` prints on its own reference cells.
ReferenceColours printed_reference_colours(const MarkerFamily& family);

// Reference colours as seen, made comparable with the printed ones: where most of the family's
// `either` cells (family.h: a tagCircle's cells outside the circle) look white, the marker is the
// print that leaves them white, and their colours are flipped; those that still differ from the
// printed colour are the few that disagree with the rest.
void settle_either_cells(const MarkerFamily& family, ReferenceColours& colours);

struct ForeignMatch {
  const MarkerFamily* family = nullptr;  // the other family whose print it is
  int id = 0;
  // Cells that differ between the sampled cells and that print: data cells plus reference cells.
  int distance = 0;
};

class ForeignCodes {
 public:
  // The foreign prints for `family`, indexed for queries up to `planned_distance` cells (the
  // decoder's bit correction; farther queries scan). Building reads every code of the families
  // whose border squares can pass for this family's (same polarity; for reversed borders also
  // the same side in cells): 3 ms for a black-bordered family, 5 to 25 ms for AprilTag's
  // reversed-border families (their big sets share border squares, up to 270 000 prints and 10
  // MiB). The family must outlive it; rival() is const and thread-safe.
  ForeignCodes(const MarkerFamily& family, int planned_distance);
  ~ForeignCodes();
  ForeignCodes(ForeignCodes&&) noexcept;
  ForeignCodes& operator=(ForeignCodes&&) noexcept;

  // The foreign print that explains the sampled cells (data code in `family`'s bit order, as
  // sampled with the quad's first corner as top-left, and the colours on its reference cells,
  // settled by settle_either_cells) at
  // least as well as a reading `reading_distance` cells from one of the family's own ids
  // (strictly better for a print at another scale), if there is one.
  std::optional<ForeignMatch> rival(std::uint64_t sampled_code,
                                    const ReferenceColours& sampled_references,
                                    int reading_distance) const;

  // Foreign prints held (each turn counts once).
  std::size_t size() const;

 private:
  // Prints of one scale and their index (markers/internal/, so defined in the .cc).
  struct Group;
  // The data code followed by the colours of the varying reference cells, one bit each: the
  // Hamming distance between two of them is the number of cells that tell their prints apart,
  // but for the reference cells where every foreign print shows the same colour.
  std::uint64_t extended_code(std::uint64_t code, const ReferenceColours& references) const;

  ReferenceColours own_references_;
  // The reference cells on which the foreign prints differ among themselves (a reversed-border
  // family's fixed corners where others have data), as indices and as a mask, and the one colour
  // they all show on the others.
  std::vector<std::size_t> varying_references_;
  ReferenceColours varying_mask_;
  ReferenceColours common_references_;
  // Prints at the family's scale, and at another (rivals only when strictly closer): two.
  std::vector<Group> groups_;
};

}  // namespace waymark
