#include "frame_set.h"

#include <algorithm>
#include <string>
#include <utility>

#include "visp_data.h"

namespace waymark::bench {
namespace {

TruthMarker truth_of(const MarkerTruth& m) {
  return {std::string(m.family->name()), m.id, m.corners_px, m.side_px, m.tilt_deg,
          m.occluded_border_fraction};
}

Frame frame_of(cv::Mat gray, std::string source) {
  Frame frame;
  frame.gray = std::move(gray);
  frame.source = std::move(source);
  return frame;
}

std::string resolution_of(int width_px, int height_px) {
  return std::to_string(width_px) + "x" + std::to_string(height_px);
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

void add_marker_frames(const BucketSpec& spec, const std::vector<NaturalPhoto>& photos,
                       Bucket& bucket) {
  bucket.resolution = resolution_of(spec.views.width_px, spec.views.height_px);
  bucket.families = spec.views.families;
  MarkerViewSpec views = spec.views;
  for (const NaturalPhoto& photo : photos) views.background_photos.push_back(photo.gray);
  const bool own_photo = spec.photo_background != PhotoBackground::kAsDrawn;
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
      for (const MarkerTruth& m : view.markers) frame.markers.push_back(truth_of(m));
    }
    bucket.frames.push_back(std::move(frame));
  }
  if (spec.empty) {
    const std::size_t count = std::min(photos.size(), static_cast<std::size_t>(spec.photo_frames));
    for (std::size_t i = 0; i < count; ++i) {
      bucket.frames.push_back(
          frame_of(cover_crop(photos[i].gray, views.width_px, views.height_px), photos[i].name));
    }
  }
}

void add_object_frames(const BucketSpec& spec, const std::vector<NaturalPhoto>& photos,
                       Bucket& bucket) {
  bucket.resolution = resolution_of(spec.objects.width_px, spec.objects.height_px);
  bucket.families = spec.objects.families;
  MarkerObjectViewSpec objects = spec.objects;
  for (const NaturalPhoto& photo : photos) objects.background_photos.push_back(photo.gray);
  for (int i = 0; i < spec.frames; ++i) {
    const MarkerObjectView view =
        random_marker_object_view(objects, spec.seed + static_cast<std::uint64_t>(i));
    Frame frame = frame_of(view.rendered.gray, "render #" + std::to_string(i));
    for (const ObjectTag& tag : view.tags) frame.markers.push_back(truth_of(tag.marker));
    bucket.frames.push_back(std::move(frame));
  }
}

void add_charuco_frames(const BucketSpec& spec, const std::vector<NaturalPhoto>& photos,
                        Bucket& bucket) {
  bucket.resolution = resolution_of(spec.charuco.width_px, spec.charuco.height_px);
  bucket.families = {spec.charuco.board.family};
  CharucoViewSpec charuco = spec.charuco;
  for (const NaturalPhoto& photo : photos) charuco.background_photos.push_back(photo.gray);
  for (int i = 0; i < spec.frames; ++i) {
    const CharucoView view =
        random_charuco_view(charuco, spec.seed + static_cast<std::uint64_t>(i));
    Frame frame = frame_of(view.rendered.gray, "render #" + std::to_string(i));
    for (const MarkerTruth& m : view.markers) frame.markers.push_back(truth_of(m));
    bucket.frames.push_back(std::move(frame));
  }
}

void add_photo_frames(Bucket& bucket) {
  bucket.corner_truth = false;
  for (const MarkerPhoto& photo : charuco_photos()) {
    bucket.resolution = resolution_of(photo.gray.cols, photo.gray.rows);
    if (std::find(bucket.families.begin(), bucket.families.end(), photo.family) ==
        bucket.families.end()) {
      bucket.families.push_back(photo.family);
    }
    Frame frame = frame_of(photo.gray, photo.name);
    for (int id : photo.ids) frame.printed.push_back({photo.family, id});
    bucket.frames.push_back(std::move(frame));
  }
}

// ViSP's images: the bucket's families are the frames' own, each frame searched for its own.
void add_visp_frames(std::vector<Frame> frames, const BucketSpec& spec, Bucket& bucket) {
  bucket.resolution = resolution_of(spec.views.width_px, spec.views.height_px);
  bucket.families = frame_families(frames);
  bucket.frames = std::move(frames);
}

}  // namespace

Bucket make_bucket(const BucketSpec& spec, const std::vector<NaturalPhoto>& photos) {
  Bucket bucket;
  bucket.name = spec.name;
  bucket.note = spec.note;
  switch (spec.kind) {
    case BucketSpec::Kind::kMarkers:
      add_marker_frames(spec, photos, bucket);
      break;
    case BucketSpec::Kind::kObjects:
      add_object_frames(spec, photos, bucket);
      break;
    case BucketSpec::Kind::kCharuco:
      add_charuco_frames(spec, photos, bucket);
      break;
    case BucketSpec::Kind::kCharucoPhotos:
      add_photo_frames(bucket);
      break;
    case BucketSpec::Kind::kVispRenders:
      add_visp_frames(visp_render_frames(spec.views.width_px, spec.views.height_px), spec, bucket);
      break;
    case BucketSpec::Kind::kVispPhoto:
      add_visp_frames(visp_photo_frames(), spec, bucket);
      break;
  }
  if (!spec.searched_families.empty()) bucket.families = spec.searched_families;
  return bucket;
}

}  // namespace waymark::bench
