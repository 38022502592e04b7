#pragma once
// The frame loop of `waymark pose --target MAP.yaml`: the map's markers in every frame, the
// camera's joint pose in the map (maps/map_pose.h), one record per frame (JSON lines or CSV,
// map_record.h) and
// optionally an annotated image per frame.

#include <filesystem>
#include <iosfwd>
#include <optional>

#include <waymark/core/camera.h>
#include <waymark/io/frame_source.h>
#include <waymark/maps/map_pose.h>
#include <waymark/maps/marker_map.h>

namespace waymark::cli {

struct MapRunOptions {
  Camera camera;
  MapPoseOptions pose;
  bool csv = false;                                   // CSV instead of JSON lines (map_record.h)
  bool full_precision = false;                        // JSON numbers unrounded (as_written)
  std::optional<std::filesystem::path> annotate_dir;  // annotated frames go here
};

// The map file of --target: an unreadable file is an IoError (exit 1), a bad value in it (an
// unknown family, a repeated id, a malformed pose; maps/marker_map_file.h) an InvalidArgument
// naming the line (exit 2, bad values).
MarkerMap load_map_target(const std::filesystem::path& path);

// Throws waymark::Error on bad input (a camera whose image size differs from the frames, an
// annotate path that is a file), and UnreadableFrames after the last frame when some frames
// could not be read (their records say why).
void run_map_pose(FrameSource& source, const MarkerMap& map, const MapRunOptions& options,
                  std::ostream& out);

}  // namespace waymark::cli
