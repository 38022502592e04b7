#pragma once
// The benchmark's problems: buckets of rendered frames with markers and exact ground truth
// (sim/marker_views.h; tags on boxes, sim/marker_object_views.h; ChArUco boards,
// sim/charuco_views.h), each bucket one stressor at one resolution, frames without markers
// (rendered clutter and natural photos), all reproducible from one seed, and real photos of
// markers scored by their ids (charuco_photos.h).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include <waymark/sim/charuco_views.h>
#include <waymark/sim/marker_object_views.h>
#include <waymark/sim/marker_views.h>

#include "charuco_photos.h"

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

// A marker a photo without corner truth may show: its family and id.
struct PhotoMarker {
  std::string family;
  int id = 0;
};

struct Frame {
  cv::Mat gray;                      // CV_8UC1
  std::string source;                // "render #3" or a photo's file name
  std::vector<TruthMarker> markers;  // empty for a frame without markers or corner truth
  // A photo without corner truth: the markers printed there. A detection of one of them counts
  // as found (once), any other detection is a false positive. Empty for every other frame.
  std::vector<PhotoMarker> printed;
};

// How a bucket is made, by kind:
//   kMarkers: `frames` views of `views` from `seed`, or (`empty`) frames without markers:
//             `frames` rendered backgrounds under the views' conditions followed by the first
//             `photo_frames` natural photos;
//   kObjects: `frames` views of `objects` from `seed`;
//   kCharuco: `frames` views of `charuco` from `seed`;
//   kCharucoPhotos: the real photos of charuco_photos.h, as shipped.
struct BucketSpec {
  enum class Kind { kMarkers, kObjects, kCharuco, kCharucoPhotos };
  std::string name;  // "side_10_14", "occlusion_10", "empty", "cubes", ...
  Kind kind = Kind::kMarkers;
  MarkerViewSpec views;
  MarkerObjectViewSpec objects;
  CharucoViewSpec charuco;
  int frames = 0;
  bool empty = false;
  int photo_frames = 0;
  std::uint64_t seed = 0;
};

struct Bucket {
  std::string name;
  std::string resolution;             // "640x480"
  std::vector<std::string> families;  // what every method looks for in this bucket
  bool corner_truth = true;           // false for photos scored by their printed ids
  std::vector<Frame> frames;
};

// Renders the bucket (or loads its photos). `photos` are the natural photos (grey, any size):
// backgrounds of the views and, for an empty bucket, frames of their own (scaled to cover the
// size and centre-cropped).
Bucket make_bucket(const BucketSpec& spec, const std::vector<NaturalPhoto>& photos);

}  // namespace waymark::bench
