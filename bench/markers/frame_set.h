#pragma once
// The benchmark's problems: buckets of rendered frames with markers and exact ground truth
// (sim/marker_views.h), each bucket one stressor at one resolution, and frames without markers
// (rendered clutter and natural photos), all reproducible from one seed.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include <waymark/sim/marker_views.h>

#include "method.h"

#include "natural_photos.h"

namespace waymark::bench {

struct TruthMarker {
  std::string family;
  int id = 0;
  Quad corners_px;  // TL, TR, BR, BL as printed
  double side_px = 0;
  double tilt_deg = 0;
  double occluded_border_fraction = 0;
};

struct Frame {
  cv::Mat gray;                      // CV_8UC1
  std::string source;                // "render #3" or a photo's file name
  std::vector<TruthMarker> markers;  // empty for a frame without markers
};

// How a bucket is made: `frames` views of `views` from `seed`, or (`empty`) frames without
// markers: `frames` rendered backgrounds under the views' conditions followed by the first
// `photo_frames` natural photos.
struct BucketSpec {
  std::string name;  // "side_10_14", "occlusion_10", "empty", ...
  MarkerViewSpec views;
  int frames = 0;
  bool empty = false;
  int photo_frames = 0;
  std::uint64_t seed = 0;
};

struct Bucket {
  std::string name;
  std::string resolution;             // "640x480"
  std::vector<std::string> families;  // what every method looks for in this bucket
  std::vector<Frame> frames;
};

// Renders the bucket. `photos` are the natural photos (grey, any size): backgrounds of the
// views and, for an empty bucket, frames of their own (scaled to cover the size and
// centre-cropped).
Bucket make_bucket(const BucketSpec& spec, const std::vector<NaturalPhoto>& photos);

}  // namespace waymark::bench
