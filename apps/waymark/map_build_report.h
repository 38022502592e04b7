#pragma once
// What `waymark map build` prints about the map it built (maps/map_builder.h): a readable
// report, or the same as one JSON object.

#include <iosfwd>

#include <nlohmann/json.hpp>

#include <waymark/maps/map_builder.h>

namespace waymark::cli {

// Per marker: id, views, RMS, position sigma and its caveats or why it was left out; per view:
// its RMS and markers; then the totals.
void write_map_build_report(std::ostream& out, const MarkerMapBuild& build);

// The same fields: "markers" (family, id, status: mapped, moved, unconnected or two_prints;
// views, reprojection_rms_px, sigma_mm, caveats, disagreeing_views, views_seen_twice), "views"
// (source, posed, markers_used, reprojection_rms_px), "reprojection_rms_px", "corner_sigma_px".
nlohmann::json map_build_json(const MarkerMapBuild& build);

}  // namespace waymark::cli
