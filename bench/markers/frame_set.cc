#include "frame_set.h"

#include <algorithm>

#include "visp_data.h"

namespace waymark::bench {
namespace {

std::vector<Frame> visp_frames(const BucketSpec& spec) {
  if (spec.source == FrameSource::kVispPhoto) return visp_photo_frames();
  return visp_render_frames(spec.views.width_px, spec.views.height_px);
}

// The union of the frames' own families, in the order they first appear.
std::vector<std::string> frame_families(const std::vector<Frame>& frames) {
  std::vector<std::string> families;
  for (const Frame& frame : frames) {
    for (const std::string& f : frame.families) {
      if (std::find(families.begin(), families.end(), f) == families.end()) families.push_back(f);
    }
  }
  return families;
}

// Frame i's background for kScaled and kNative: photo i, prepared at the frame's size so the
// renderer uses it pixel for pixel (MarkerViewSpec::background_photos).
MarkerViewSpec photo_views(const BucketSpec& spec, const NaturalPhoto& photo) {
  MarkerViewSpec views = spec.views;
  views.background = MarkerViewSpec::BackgroundKind::kPhoto;
  views.background_photos = {spec.photo_background == PhotoBackground::kScaled
                                 ? cover_crop(photo.gray, views.width_px, views.height_px)
                                 : native_scale(photo.gray, views.width_px, views.height_px)};
  return views;
}

std::vector<Frame> rendered_frames(const BucketSpec& spec,
                                   const std::vector<NaturalPhoto>& photos) {
  MarkerViewSpec views = spec.views;
  for (const NaturalPhoto& photo : photos) views.background_photos.push_back(photo.gray);
  const bool own_photo = spec.photo_background != PhotoBackground::kAsDrawn;
  std::vector<Frame> frames;
  for (int i = 0; i < spec.frames; ++i) {
    const std::uint64_t seed = spec.seed + static_cast<std::uint64_t>(i);
    Frame frame;
    frame.source = "render #" + std::to_string(i);
    if (spec.empty) {
      frame.gray = random_empty_marker_view(views, seed);
      frame.source = "rendered background #" + std::to_string(i);
    } else {
      MarkerView view;
      if (own_photo) {
        const NaturalPhoto& photo = photos.at(static_cast<std::size_t>(i) % photos.size());
        frame.source += " on " + photo.name;
        view = random_marker_view(photo_views(spec, photo), seed);
      } else {
        view = random_marker_view(views, seed);
      }
      frame.gray = view.rendered.gray;
      for (const MarkerTruth& m : view.markers) {
        frame.markers.push_back({std::string(m.family->name()), m.id, m.corners_px, m.side_px,
                                 m.tilt_deg, m.occluded_border_fraction});
      }
    }
    frames.push_back(std::move(frame));
  }
  if (spec.empty) {
    const std::size_t count = std::min(photos.size(), static_cast<std::size_t>(spec.photo_frames));
    for (std::size_t i = 0; i < count; ++i) {
      frames.push_back(
          {cover_crop(photos[i].gray, views.width_px, views.height_px), photos[i].name, {}, {}});
    }
  }
  return frames;
}

}  // namespace

Bucket make_bucket(const BucketSpec& spec, const std::vector<NaturalPhoto>& photos) {
  Bucket bucket;
  bucket.name = spec.name;
  bucket.resolution =
      std::to_string(spec.views.width_px) + "x" + std::to_string(spec.views.height_px);
  bucket.note = spec.note;
  if (spec.source == FrameSource::kRendered) {
    bucket.frames = rendered_frames(spec, photos);
    bucket.families = spec.searched_families.empty() ? spec.views.families : spec.searched_families;
  } else {
    bucket.frames = visp_frames(spec);
    bucket.families = frame_families(bucket.frames);
  }
  return bucket;
}

}  // namespace waymark::bench
