#pragma once
// The buckets of each mode: which stressor, at which resolutions, how many frames.

#include <cstdint>
#include <string>
#include <vector>

#include "frame_set.h"
#include "harness_main.h"

namespace waymark::bench {

// Every bucket of `mode`; bucket i draws its frames from a seed derived from `seed` and i.
std::vector<BucketSpec> bucket_specs(Mode mode, std::uint64_t seed);

}  // namespace waymark::bench
