#pragma once
// The frame loop shared by `waymark detect`, `waymark pose` and `waymark demo` for a
// checkerboard target: detect in every frame, optionally solve and smooth the pose, write one
// record per frame (JSON lines or CSV) and optionally an annotated image per frame.

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>

#include <waymark/boards/checkerboard.h>
#include <waymark/core/camera.h>
#include <waymark/core/rigid3.h>
#include <waymark/io/frame_source.h>

namespace waymark::cli {

struct CheckerboardRunOptions {
  std::string target_spec;       // as the user wrote it, echoed in every record
  std::optional<Camera> camera;  // set: solve the pose (waymark pose)
  bool smooth = false;           // temporal filter on the pose (needs camera)
  bool csv = false;              // CSV instead of JSON lines
  bool full_precision = false;   // JSON numbers unrounded (as_written)
  std::optional<std::filesystem::path> annotate_dir;  // annotated frames go here
};

// What a run saw, for callers that summarise it (the demo compares with ground truth).
struct CheckerboardFrameOutcome {
  int frame_index = 0;
  double time_s = 0;
  bool detected = false;
  std::optional<Rigid3> camera_from_board;           // filtered when smoothing
  std::optional<Rigid3> measured_camera_from_board;  // this frame's own solve, never filtered
};

// Runs the loop over every frame of `source`, writing records to `out`. Throws waymark::Error
// on bad input (a camera whose image size differs from the frames, an annotate path that is a
// file), and UnreadableFrames after the last frame when some frames could not be read (their
// records say why). `on_frame`, when given, sees each frame's outcome (not of those frames).
void run_checkerboard(FrameSource& source, const Checkerboard& board,
                      const CheckerboardRunOptions& options, std::ostream& out,
                      const std::function<void(const CheckerboardFrameOutcome&)>& on_frame = {});

}  // namespace waymark::cli
