// Marker map files (maps/marker_map_file.h): the input is the file's YAML text. Parsing must give
// a map or throw waymark::Error, and a map it gives must hold what MarkerMap promises: each
// (family, id) once, a positive side and a finite pose with a unit rotation; each point named once
// and finite.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include <waymark/core/error.h>
#include <waymark/maps/marker_map_file.h>

#include "fuzz_check.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string yaml(reinterpret_cast<const char*>(data), size);
  try {
    const waymark::MarkerMap map = waymark::parse_marker_map_yaml(yaml, "fuzz.yaml");
    for (const waymark::MapMarker& m : map.markers()) {
      waymark::fuzz::check(map.find(*m.family, m.id) == &m, "each (family, id) once");
      waymark::fuzz::check(m.side_m > 0 && std::isfinite(m.side_m), "a positive side");
      waymark::fuzz::check(m.map_from_marker.translation_m().allFinite(), "a finite translation");
      waymark::fuzz::check(std::abs(m.map_from_marker.rotation().norm() - 1) < 1e-9,
                           "a unit rotation");
    }
    for (const waymark::MapPoint& p : map.points()) {
      waymark::fuzz::check(!p.name.empty() && p.in_map_m.allFinite(), "a named, finite point");
      std::size_t same_name = 0;
      for (const waymark::MapPoint& q : map.points()) same_name += q.name == p.name ? 1 : 0;
      waymark::fuzz::check(same_name == 1, "each point's name once");
    }
  } catch (const waymark::Error&) {
  }
  return 0;
}
