#include "map_build_markers.h"

#include <charconv>

#include <waymark/core/error.h>

namespace waymark::cli {
namespace {

int parse_anchor_id(const std::string& text, const std::string& anchor) {
  int id = -1;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, id);
  if (text.empty() || ec != std::errc() || ptr != end || id < 0)
    throw InvalidArgument("--anchor " + anchor +
                          ": expected a marker id (a whole number) or FAMILY:ID");
  return id;
}

// "apriltag_36h11, aruco_6x6_250": the families mapped, for messages.
std::string names(const std::vector<MarkerFamilySpec>& families) {
  std::string out;
  for (const MarkerFamilySpec& f : families)
    out += (out.empty() ? "" : ", ") + std::string(f.family->name());
  return out;
}

}  // namespace

std::vector<MarkerFamilySpec> map_build_families(const std::string& family, const std::string& side,
                                                 const std::vector<std::string>& markers) {
  if (!side.empty() && family.empty())
    throw InvalidArgument("--side " + side +
                          " without --family: give --family with it, or a side per family as "
                          "--markers marker:FAMILY:SIDE");
  if (!family.empty() && side.empty())
    throw InvalidArgument("--family " + family +
                          " without --side: give its printed side, e.g. "
                          "--side 50mm, or --markers marker:" +
                          family + ":SIDE");
  if (!family.empty() && !markers.empty())
    throw InvalidArgument(
        "--family/--side and --markers together: give every family as "
        "--markers marker:FAMILY:SIDE (repeat it), or the one family as "
        "--family F --side S");
  if (family.empty() && markers.empty())
    throw InvalidArgument(
        "no markers to map: give --markers marker:FAMILY:SIDE (repeat it for "
        "each family), or --family F --side S");
  std::vector<MarkerFamilySpec> specs;
  if (!family.empty()) {
    const MarkerFamily& known = marker_family(family);  // names the known ones if unknown
    try {
      specs.push_back(parse_marker_family_spec("marker:" + std::string(known.name()) + ":" + side));
    } catch (const InvalidArgument& e) {
      throw InvalidArgument("--side " + side + ": " + e.what());
    }
    return specs;
  }
  for (const std::string& text : markers) {
    MarkerFamilySpec spec;
    try {
      spec = parse_marker_family_spec(text);
    } catch (const InvalidArgument& e) {
      throw InvalidArgument("--markers " + text + ": " + e.what());
    }
    bool repeated = false;
    for (const MarkerFamilySpec& earlier : specs) {
      if (earlier.family != spec.family) continue;
      if (earlier.side_m != spec.side_m)
        throw InvalidArgument("--markers: " + std::string(spec.family->name()) +
                              " is given twice with two sides (" + earlier.describe() + " and " +
                              spec.describe() + "); give each family once");
      repeated = true;
    }
    if (!repeated) specs.push_back(spec);
  }
  return specs;
}

MapAnchor map_build_anchor(const std::string& anchor,
                           const std::vector<MarkerFamilySpec>& families) {
  const std::size_t colon = anchor.rfind(':');
  if (colon == std::string::npos) {
    if (families.size() != 1)
      throw InvalidArgument("--anchor " + anchor + ": several families are mapped (" +
                            names(families) + "); name the anchor's as --anchor FAMILY:ID");
    return {families.front().family, parse_anchor_id(anchor, anchor)};
  }
  const MarkerFamily& family = marker_family(anchor.substr(0, colon));
  for (const MarkerFamilySpec& f : families) {
    if (f.family == &family) return {&family, parse_anchor_id(anchor.substr(colon + 1), anchor)};
  }
  throw InvalidArgument("--anchor " + anchor + ": " + std::string(family.name()) +
                        " is not among the families mapped (" + names(families) + ")");
}

}  // namespace waymark::cli
