#include <waymark/maps/marker_map.h>

#include <algorithm>
#include <cmath>

#include <waymark/core/error.h>

namespace waymark {
namespace {

std::string marker_name(const MapMarker& marker) {
  return std::string(marker.family->name()) + " id " + std::to_string(marker.id);
}

void check_metadata(const MapMarker& marker) {
  const auto& entries = marker.metadata;
  for (auto it = entries.begin(); it != entries.end(); ++it) {
    const auto same_key = [&](const auto& entry) { return entry.first == it->first; };
    if (std::any_of(entries.begin(), it, same_key)) {
      throw InvalidArgument("map marker " + marker_name(marker) + ": metadata key '" + it->first +
                            "' is given twice; keep one");
    }
  }
}

}  // namespace

void MarkerMap::add(MapMarker marker) {
  if (marker.family == nullptr) throw InvalidArgument("map marker: no family given");
  if (!marker.family->has_id(marker.id)) {
    throw InvalidArgument("map marker " + marker_name(marker) + ": " +
                          std::string(marker.family->name()) + " has ids 0 to " +
                          std::to_string(marker.family->code_count() - 1));
  }
  if (!(marker.side_m > 0) || !std::isfinite(marker.side_m)) {
    throw InvalidArgument("map marker " + marker_name(marker) +
                          ": the side must be a positive length in metres (got " +
                          std::to_string(marker.side_m) + ")");
  }
  check_metadata(marker);
  if (find(*marker.family, marker.id) != nullptr) {
    throw InvalidArgument("map marker " + marker_name(marker) +
                          " is in the map twice; each marker may appear once");
  }
  markers_.push_back(std::move(marker));
}

void MarkerMap::add_point(MapPoint point) {
  if (point.name.empty()) throw InvalidArgument("map point: it needs a name");
  if (!point.in_map_m.allFinite()) {
    throw InvalidArgument("map point '" + point.name + "': its coordinates must be finite");
  }
  const auto same_name = [&](const MapPoint& p) { return p.name == point.name; };
  if (std::any_of(points_.begin(), points_.end(), same_name)) {
    throw InvalidArgument("map point '" + point.name +
                          "' is in the map twice; each name may appear once");
  }
  points_.push_back(std::move(point));
}

const MapMarker* MarkerMap::find(const MarkerFamily& family, int id) const {
  for (const MapMarker& marker : markers_) {
    if (marker.id == id && marker.family->name() == family.name()) return &marker;
  }
  return nullptr;
}

std::vector<std::string> MarkerMap::family_names() const {
  std::vector<std::string> names;
  for (const MapMarker& marker : markers_) {
    const std::string name(marker.family->name());
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  }
  return names;
}

}  // namespace waymark
