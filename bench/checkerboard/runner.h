#pragma once
// Runs every method on the same frames and records, per frame, what it found and how long the
// detector call took.

#include <optional>
#include <string>
#include <vector>

#include <waymark/boards/checkerboard.h>

#include "frame_set.h"
#include "method.h"
#include "scoring.h"

namespace waymark::bench {

struct RunOptions {
  // Each frame is detected this many times and the median time kept, which removes most of the
  // noise from other processes on a shared machine. Calls slower than `single_call_ms` are not
  // repeated (their noise is small relative to their time, and repeating them would dominate
  // the run). Defaults: 3 repeats, 150 ms.
  int repeats = 3;
  double single_call_ms = 150;
  // A detection is correct when every corner is within this distance of the truth (px).
  double tolerance_px = 2.0;

  // Throws InvalidArgument naming the first field out of range (repeats >= 1,
  // single_call_ms >= 0, tolerance_px > 0).
  void validate() const;
};

struct FrameResult {
  std::string source;  // Frame::source
  bool has_board = false;
  double min_square_px = 0;
  bool found = false;  // the method returned a board (right or wrong)
  Score score;         // filled when found and the frame has a board
  double ms = 0;       // median time of the detector call
};

// The results of one method on one grid at one resolution; `supported` is false (and `frames`
// empty) when the method cannot look for that grid.
struct Cell {
  std::string method;
  std::string resolution;  // "640x480"
  CheckerboardGrid grid;
  bool supported = false;
  std::vector<FrameResult> frames;
};

// Runs every method on every frame (board frames then empty frames), one frame at a time for all
// methods so that slow drifts in machine load hit every method alike. Returns one Cell per
// method, in `methods` order. Prints a progress dot per 10 frames to stderr.
std::vector<Cell> run_methods(const std::vector<Method>& methods, const CheckerboardGrid& grid,
                              const std::string& resolution, const std::vector<Frame>& board_frames,
                              const std::vector<Frame>& empty_frames, const RunOptions& options);

}  // namespace waymark::bench
