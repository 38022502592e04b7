#pragma once
// The benchmark's problems: buckets of rendered frames with markers and exact ground truth
// (sim/marker_views.h; tags on boxes, sim/marker_object_views.h; ChArUco boards,
// sim/charuco_views.h), each bucket one stressor at one resolution, frames without markers
// (rendered clutter and natural photos), all reproducible from one seed, and frames the project
// did not make: ViSP's AprilTag images (visp_data.h) and real photos of markers scored by their
// ids (charuco_photos.h).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include <waymark/sim/charuco_views.h>
#include <waymark/sim/marker_object_views.h>
#include <waymark/sim/marker_views.h>

#include "charuco_photos.h"

#include "marker_method.h"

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
  cv::Mat gray;        // CV_8UC1
  std::string source;  // "render #3", a photo's file name or a ViSP image
  // Every marker in view, of the searched families or not (a method is scored on those of the
  // families it searched; a detection at any other is a false positive). Empty: no markers, or a
  // photo without corner truth.
  std::vector<TruthMarker> markers;
  // The families searched on this frame; empty: the bucket's. ViSP's renders show one family
  // each, and each is searched for its own.
  std::vector<std::string> families;
  // A photo without corner truth: the markers printed there. A detection of one of them counts
  // as found (once), any other detection is a false positive. Empty for every other frame.
  std::vector<PhotoMarker> printed;
};

// The natural photo behind rendered markers (kMarkers).
enum class PhotoBackground {
  kAsDrawn,  // as `views` draw it (kMixed: a photo on 30 % of the frames, resized to the frame)
  kScaled,   // a photo on every frame, scaled to cover the frame (cover_crop)
  kNative,   // a photo on every frame at its own pixel scale, cropped or mirror-tiled
             // (native_scale)
};

// How a bucket is made, by kind (where its frames come from):
//   kMarkers: `frames` views of `views` from `seed` (on photos as `photo_background` says), or
//             (`empty`) frames without markers: `frames` rendered backgrounds under the views'
//             conditions followed by the first `photo_frames` natural photos;
//   kObjects: `frames` views of `objects` from `seed`;
//   kCharuco: `frames` views of `charuco` from `seed`;
//   kCharucoPhotos: the real photos of charuco_photos.h, as shipped;
//   kVispRenders: ViSP's AprilTag renders at views.width_px x views.height_px (visp_data.h);
//   kVispPhoto: ViSP's AprilTag photo (visp_data.h).
struct BucketSpec {
  enum class Kind { kMarkers, kObjects, kCharuco, kCharucoPhotos, kVispRenders, kVispPhoto };
  std::string name;  // "side_10_14", "occlusion_10", "empty", "cubes", ...
  Kind kind = Kind::kMarkers;
  MarkerViewSpec views;  // kMarkers; for ViSP's images only its resolution counts
  MarkerObjectViewSpec objects;
  CharucoViewSpec charuco;
  int frames = 0;
  bool empty = false;
  int photo_frames = 0;
  // kMarkers only. kScaled, kNative: frame i shows photo i (modulo their count).
  PhotoBackground photo_background = PhotoBackground::kAsDrawn;
  // What every method looks for; empty: the families the frames were made with (views.families,
  // objects.families, the board's family, the photos' or ViSP's frames' families). Families
  // drawn but not searched put markers in view that must not be reported (foreign_families).
  std::vector<std::string> searched_families;
  std::string note;  // printed under the bucket's heading (where its truth comes from, ...)
  std::uint64_t seed = 0;
};

struct Bucket {
  std::string name;
  std::string resolution;             // "640x480"
  std::vector<std::string> families;  // what every method looks for (Frame::families may narrow)
  std::string note;
  bool corner_truth = true;  // false for photos scored by their printed ids
  std::vector<Frame> frames;
};

// Renders the bucket, or reads its photos or ViSP's images. `photos` are the natural photos
// (grey, any size): backgrounds of the views and, for an empty bucket, frames of their own
// (scaled to cover the size and centre-cropped).
Bucket make_bucket(const BucketSpec& spec, const std::vector<NaturalPhoto>& photos);

}  // namespace waymark::bench
