#pragma once
// The frame loop of `waymark detect --family ...` and `waymark pose --target marker:...`: every
// marker of the given families in every frame, with its pose when a camera is given, one record
// per frame (JSON lines or CSV) and optionally an annotated image per frame.

#include <filesystem>
#include <iosfwd>
#include <optional>

#include <waymark/core/camera.h>
#include <waymark/detect/marker_detector.h>
#include <waymark/io/frame_source.h>
#include <waymark/markers/marker_spec.h>
#include <waymark/pose/marker_pose.h>

namespace waymark::cli {

// What `waymark pose` adds: the markers' size and the camera that sees them.
struct MarkerPoseTarget {
  MarkerFamilySpec markers;  // every marker of this family, at this size
  Camera camera;
  MarkerPoseOptions options;
};

struct MarkerRunOptions {
  MarkerDetectorOptions detector;
  // Set: solve each marker's pose (waymark pose); detector.families must then be the target's
  // family alone.
  std::optional<MarkerPoseTarget> pose;
  bool csv = false;                                   // CSV instead of JSON lines
  bool full_precision = false;                        // JSON numbers unrounded (as_written)
  std::optional<std::filesystem::path> annotate_dir;  // annotated frames go here
};

// Throws waymark::Error on bad input (an unknown family, a camera whose image size differs from
// the frames, an annotate path that is a file), and UnreadableFrames after the last frame when
// some frames could not be read (their records say why).
void run_markers(FrameSource& source, const MarkerRunOptions& options, std::ostream& out);

}  // namespace waymark::cli
