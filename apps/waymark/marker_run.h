#pragma once
// The frame loop of `waymark detect --family ...`: every marker of the given families in every
// frame, one record per frame (JSON lines or CSV) and optionally an annotated image per frame.

#include <filesystem>
#include <iosfwd>
#include <optional>

#include <waymark/detect/marker_detector.h>
#include <waymark/io/frame_source.h>

namespace waymark::cli {

struct MarkerRunOptions {
  MarkerDetectorOptions detector;
  bool csv = false;                                   // CSV instead of JSON lines
  bool full_precision = false;                        // JSON numbers unrounded (as_written)
  std::optional<std::filesystem::path> annotate_dir;  // annotated frames go here
};

// Throws waymark::Error on bad input (an unknown family, an annotate path that is a file), and
// UnreadableFrames after the last frame when some frames could not be read (their records say
// why).
void run_markers(FrameSource& source, const MarkerRunOptions& options, std::ostream& out);

}  // namespace waymark::cli
