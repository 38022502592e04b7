#pragma once
// The frame loop of `waymark pose --target charuco:...|grid:...`: the board of markers found in
// every frame (boards/board_detector.h), its joint pose (pose/board_pose.h), one JSON line per
// frame and optionally an annotated image per frame.

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>

#include <waymark/boards/marker_board.h>
#include <waymark/core/camera.h>
#include <waymark/io/frame_source.h>

namespace waymark::cli {

struct BoardRunOptions {
  std::string target_spec;  // as the user wrote it, echoed in every record
  BoardSpec board;
  Camera camera;
  bool full_precision = false;                        // JSON numbers unrounded (as_written)
  std::optional<std::filesystem::path> annotate_dir;  // annotated frames go here
};

// Throws waymark::Error on bad input (a camera whose image size differs from the frames, an
// annotate path that is a file), and UnreadableFrames after the last frame when some frames
// could not be read (their records say why).
void run_board(FrameSource& source, const BoardRunOptions& options, std::ostream& out);

}  // namespace waymark::cli
