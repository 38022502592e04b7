#pragma once
// Which markers `waymark map build` maps and how big each family is printed, from its command
// line: either the one-family shorthand `--family F --side S`, or `--markers marker:FAMILY:SIDE`
// repeated, one per family (the grammar of `pose --target`, markers/marker_spec.h); and the
// anchor, `--anchor ID` (with one family) or `--anchor FAMILY:ID`.

#include <string>
#include <vector>

#include <waymark/markers/family.h>
#include <waymark/markers/marker_spec.h>

namespace waymark::cli {

// One spec per family, in the order given. Throws InvalidArgument, before any image is read, for
// a --side without --family or the reverse, --family/--side mixed with --markers, neither given,
// a spec that does not parse (its message), and a family given twice with two sides (the same
// side twice is taken once).
std::vector<MarkerFamilySpec> map_build_families(const std::string& family, const std::string& side,
                                                 const std::vector<std::string>& markers);

struct MapAnchor {
  const MarkerFamily* family = nullptr;
  int id = 0;
};
// `ID` names a marker of the one family mapped; `FAMILY:ID` any of them. Throws InvalidArgument
// for a bare ID with several families, a family not mapped, or an id that is not a whole number.
MapAnchor map_build_anchor(const std::string& anchor,
                           const std::vector<MarkerFamilySpec>& families);

}  // namespace waymark::cli
