#pragma once
// A marker map: square markers fixed in one frame, the map frame, each with its pose there and
// free-form metadata (a station name, a bay number) that comes back with every sighting of it.
// The camera's pose in the map from whatever map markers it sees is maps/map_pose.h; the file
// that holds a map is maps/marker_map_file.h.

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include <waymark/core/rigid3.h>
#include <waymark/markers/family.h>

namespace waymark {

struct MapMarker {
  const MarkerFamily* family = nullptr;  // one of marker_family()'s families
  int id = 0;                            // in the family's range
  double side_m = 0;                     // the printed square's side (markers/family.h), metres
  // Takes a point in the marker's frame (markers/marker_geometry.h: origin at the printed
  // square's centre, x right, y up as printed, z out of the face) into the map frame.
  Rigid3 map_from_marker;
  // Key/value pairs in the order the file gives them; keys are unique.
  std::vector<std::pair<std::string, std::string>> metadata;
};

// A named 3-D point fixed in the map frame that is no marker: a docking spot, a bay's centre, a
// tool's tip. It comes back in the camera's image wherever the map's pose is known, so a robot
// (or a person reading an annotated frame) sees where it lies.
struct MapPoint {
  std::string name;  // non-empty, unique in the map
  Eigen::Vector3d in_map_m = Eigen::Vector3d::Zero();
};

class MarkerMap {
 public:
  // Throws InvalidArgument when the marker has no family, an id outside its family's range, a
  // side that is not positive and finite, a repeated metadata key, or repeats the (family, id) of
  // a marker already in the map: a detection must name one marker.
  void add(MapMarker marker);

  // Throws InvalidArgument when the name is empty or already in the map, or a coordinate is not
  // finite.
  void add_point(MapPoint point);

  const std::vector<MapMarker>& markers() const { return markers_; }
  const std::vector<MapPoint>& points() const { return points_; }
  // The marker (family, id), or nullptr when the map has none.
  const MapMarker* find(const MarkerFamily& family, int id) const;
  // The names of the families the map uses, each once, in the order of first use: what a
  // detector must look for.
  std::vector<std::string> family_names() const;

 private:
  std::vector<MapMarker> markers_;
  std::vector<MapPoint> points_;
};

}  // namespace waymark
