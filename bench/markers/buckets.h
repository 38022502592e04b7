#pragma once
// The buckets of each mode: which stressor, at which resolutions, how many frames.

#include <cstdint>
#include <string>
#include <vector>

#include "frame_set.h"

namespace waymark::bench {

enum class Mode {
  kFull,   // the numbers we quote: every bucket, the size buckets at three resolutions
  kQuick,  // the same buckets at 640x480 with few frames, for iterating
  kSmoke,  // two tiny buckets and an empty one, for ctest: checks the harness, not the numbers
};

std::string mode_name(Mode mode);

// Every bucket of `mode`; bucket i draws its frames from a seed derived from `seed` and i.
std::vector<BucketSpec> bucket_specs(Mode mode, std::uint64_t seed);

}  // namespace waymark::bench
