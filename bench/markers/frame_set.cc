#include "frame_set.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <waymark/core/error.h>

namespace waymark::bench {
namespace {}  // namespace

Bucket make_bucket(const BucketSpec& spec, const std::vector<NaturalPhoto>& photos) {
  Bucket bucket;
  bucket.name = spec.name;
  bucket.resolution =
      std::to_string(spec.views.width_px) + "x" + std::to_string(spec.views.height_px);
  bucket.families = spec.views.families;
  MarkerViewSpec views = spec.views;
  for (const NaturalPhoto& photo : photos) views.background_photos.push_back(photo.gray);
  for (int i = 0; i < spec.frames; ++i) {
    const std::uint64_t seed = spec.seed + static_cast<std::uint64_t>(i);
    Frame frame;
    frame.source = "render #" + std::to_string(i);
    if (spec.empty) {
      frame.gray = random_empty_marker_view(views, seed);
      frame.source = "rendered background #" + std::to_string(i);
    } else {
      const MarkerView view = random_marker_view(views, seed);
      frame.gray = view.rendered.gray;
      for (const MarkerTruth& m : view.markers) {
        frame.markers.push_back({std::string(m.family->name()), m.id, m.corners_px, m.side_px,
                                 m.tilt_deg, m.occluded_border_fraction});
      }
    }
    bucket.frames.push_back(std::move(frame));
  }
  if (spec.empty) {
    const std::size_t count = std::min(photos.size(), static_cast<std::size_t>(spec.photo_frames));
    for (std::size_t i = 0; i < count; ++i) {
      bucket.frames.push_back(
          {cover_crop(photos[i].gray, views.width_px, views.height_px), photos[i].name, {}});
    }
  }
  return bucket;
}

}  // namespace waymark::bench
