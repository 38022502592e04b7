#pragma once
// Marker map files: the YAML form of a MarkerMap (maps/marker_map.h), read and written.
// examples/maps/ holds an
// example (a4_six_markers.yaml, the tests load it) and README.md there repeats this schema.
//
// Schema (units in the names; every field REQUIRED unless marked optional; an unknown field is an
// error, so a typo cannot silently fall back to a default):
//
//   markers:                       a list of at least one marker
//     - family: apriltag_36h11     a family name (markers/family.h's grammar)
//       id: 3                      in the family's range; (family, id) unique in the map
//       side_m: 0.05               the printed square's side, m (the marker size, family.h);
//                                  or border_side_m: the border square's side, AprilTag 3's
//                                  tag size (marker_spec.h); exactly one of the two
//       map_from_marker:           the marker's pose in the map frame (marker frame: origin at
//                                  the printed square's centre, x right, y up as printed, z out
//                                  of the face)
//         translation_m: [0.1, 0, 0]        the marker's centre in the map frame, m
//         quaternion_wxyz: [1, 0, 0, 0]     its rotation; unit length to within 1e-3 (then
//                                           normalised), so 4-digit values such as 0.7071 pass
//       metadata:                  optional, a map of text values that come back with every
//         station: dock A          sighting of the marker, e.g. {station: dock A, bay: "7"}
//   points:                        optional, a list of named 3-D points in the map frame that are
//     - name: dock                 no marker (a docking spot, a bay's centre); each comes back
//       in_map_m: [0, 0, -0.3]     projected into the image with the map's pose (waymark pose's
//                                  record and --annotate). Names are non-empty and unique.
//
// Errors are FormatError "FILE:LINE: FIELD: what is wrong", the line that of the offending value:
// an unknown family (with the known ones), an id out of range, a repeated (family, id), a pose
// list of the wrong length, a quaternion of non-unit length, a value that is not a finite number,
// a side that is not positive, a missing or unknown field, a metadata value that is not text, a
// point without a name or of a name already used.

#include <filesystem>
#include <string>

#include <waymark/maps/marker_map.h>

namespace waymark {

// Reads a map file. Throws IoError when it cannot be read and FormatError as above.
MarkerMap load_marker_map(const std::filesystem::path& path);

// The same from YAML text; `file_name` names it in errors.
MarkerMap parse_marker_map_yaml(const std::string& yaml, const std::string& file_name);

// The map as the schema above, side_m and metadata as given, every number in the shortest text
// that reads back as the same double: load_marker_map reads the same map back (the quaternion
// renormalised, to within 1e-15).
std::string marker_map_yaml(const MarkerMap& map);

// Writes marker_map_yaml(map) to `path` atomically (io/atomic_file.h): a failure leaves a file
// already there as it was. Throws IoError when the folder cannot be written.
void save_marker_map(const MarkerMap& map, const std::filesystem::path& path);

}  // namespace waymark
