#pragma once
// Runs every method on the same frames of a bucket and records, per frame, its score and how
// long the detector call took.

#include <string>
#include <vector>

#include "frame_set.h"
#include "marker_method.h"
#include "scoring.h"

namespace waymark::bench {

struct RunOptions {
  // Each frame is detected this many times and the median time kept, which removes most of the
  // noise from other processes on a shared machine. Default 3.
  int repeats = 3;
  // A detection is correct when every corner is within this distance of the truth (px).
  // Default 3.
  double tolerance_px = 3.0;

  // Throws InvalidArgument naming the first field out of range (repeats >= 1, tolerance_px > 0).
  void validate() const;
};

struct FrameResult {
  int frame = 0;       // index in Bucket::frames
  std::string source;  // Frame::source
  FrameScore score;
  int detections = 0;
  std::vector<Detection> found;  // what the method returned (photos compare methods on it)
  double ms = 0;                 // median time of the detector call
  bool error = false;  // the call threw: scored as finding nothing, left out of the timing
};

// The results of one method on one bucket; `supported` is false (and `frames` empty) when the
// method reads none of the bucket's families. A method runs on the frames whose families
// (Frame::families, else the bucket's) it reads at least one of.
struct Cell {
  std::string method;
  std::string bucket;
  std::string resolution;
  std::string note;                        // the bucket's
  std::vector<std::string> families;       // the bucket's
  std::vector<std::string> families_read;  // those the method read; scored on their markers only
  bool corner_truth = true;                // false: a photo bucket scored by printed ids
  bool supported = false;
  int bucket_frames = 0;            // frames in the bucket
  std::vector<FrameResult> frames;  // the frames the method ran on
  // Calls that threw (counted as finding nothing) and the first message.
  int errors = 0;
  std::string first_error;
};

// Runs every method on every frame, one frame at a time for all methods so that slow drifts in
// machine load hit every method alike. Returns one Cell per method, in `methods` order.
std::vector<Cell> run_bucket(const std::vector<Method>& methods, const Bucket& bucket,
                             const RunOptions& options);

}  // namespace waymark::bench
