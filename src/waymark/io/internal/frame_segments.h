#pragma once
// The pieces a FrameSource plays one after another: a list of images, a video, a camera.
// Each knows only its own frames; the sequence (frame_source.cc) numbers them, applies
// `every` and shifts the times.

#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include <waymark/io/frame_source.h>

namespace waymark::internal {

class Segment {
 public:
  virtual ~Segment() = default;
  // Steps past the next frame without decoding it; false when there is none.
  virtual bool skip() = 0;
  // The next frame with `image`, `source` and `time_s` (from the segment's own zero) filled
  // in; nullopt when there is none.
  virtual std::optional<Frame> read() = 0;
};

// Images in the given order, image i at time i / images_fps.
std::unique_ptr<Segment> make_image_segment(std::vector<std::filesystem::path> images,
                                            double images_fps);
// Returns nullptr when OpenCV cannot open the file as a video.
std::unique_ptr<Segment> open_video_segment(const std::filesystem::path& video);
// Throws IoError when the camera cannot be opened.
std::unique_ptr<Segment> open_camera_segment(int device);

}  // namespace waymark::internal
