#include <waymark/io/frame_source.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <string_view>
#include <utility>

#include <opencv2/imgproc.hpp>

#include <waymark/core/error.h>
#include <waymark/io/internal/frame_segments.h>

namespace waymark {
namespace {

// The still-image formats OpenCV's imgcodecs decodes.
constexpr std::array<std::string_view, 18> kImageExtensions = {
    ".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff", ".webp", ".pgm", ".ppm",
    ".pbm", ".pnm", ".pxm",  ".jp2", ".exr", ".hdr",  ".pic",  ".sr",  ".ras"};

bool is_image_file(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return std::find(kImageExtensions.begin(), kImageExtensions.end(), extension) !=
         kImageExtensions.end();
}

int parse_camera_device(const std::string& input) {
  const std::string_view number = std::string_view(input).substr(kCameraInputPrefix.size());
  int device = -1;
  const auto [end, error] = std::from_chars(number.data(), number.data() + number.size(), device);
  if (number.empty() || error != std::errc() || end != number.data() + number.size() ||
      device < 0) {
    throw InvalidArgument("input '" + input +
                          "' is not a camera name; write camera:N with N the device number, "
                          "e.g. camera:0");
  }
  return device;
}

std::vector<std::filesystem::path> images_in_folder(const std::filesystem::path& folder) {
  std::vector<std::filesystem::path> images;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
    if (entry.is_regular_file(error) && is_image_file(entry.path())) images.push_back(entry.path());
  }
  if (error) {
    throw IoError("folder '" + folder.string() + "' cannot be listed: " + error.message());
  }
  std::sort(images.begin(), images.end());
  if (images.empty()) {
    throw IoError("folder '" + folder.string() +
                  "' holds no images (.png, .jpg, .bmp, .tif, ...); check the path");
  }
  return images;
}

class SequenceSource : public FrameSource {
 public:
  SequenceSource(std::vector<std::unique_ptr<internal::Segment>> segments,
                 const FrameSourceOptions& options)
      : segments_(std::move(segments)), options_(options) {}

  std::optional<Frame> next() override {
    while (current_ < segments_.size()) {
      if (std::optional<Frame> frame = next_in(*segments_[current_])) return frame;
      ++current_;
      if (latest_time_s_) segment_start_s_ = *latest_time_s_ + 1.0 / options_.images_fps;
    }
    return std::nullopt;
  }

 private:
  std::optional<Frame> next_in(internal::Segment& segment) {
    while (next_index_ % options_.every != 0) {
      if (!segment.skip()) return std::nullopt;
      ++next_index_;
    }
    std::optional<Frame> frame = segment.read();
    if (!frame) return std::nullopt;
    frame->index = next_index_++;
    frame->time_s += segment_start_s_;
    latest_time_s_ = std::max(latest_time_s_.value_or(frame->time_s), frame->time_s);
    if (!frame->error.empty()) return frame;
    if (frame->image.channels() == 1) {
      frame->gray = frame->image;
    } else {
      cv::cvtColor(frame->image, frame->gray, cv::COLOR_BGR2GRAY);
    }
    return frame;
  }

  std::vector<std::unique_ptr<internal::Segment>> segments_;
  FrameSourceOptions options_;
  std::size_t current_ = 0;
  int next_index_ = 0;
  double segment_start_s_ = 0;
  std::optional<double> latest_time_s_;
};

}  // namespace

FrameSource::~FrameSource() = default;

void FrameSourceOptions::validate() const {
  if (every < 1) {
    throw InvalidArgument("frame source option 'every' must be >= 1, got " + std::to_string(every));
  }
  if (!(std::isfinite(images_fps) && images_fps > 0)) {
    throw InvalidArgument("frame source option 'images_fps' must be a positive number, got " +
                          std::to_string(images_fps));
  }
}

std::unique_ptr<FrameSource> open_frame_source(const std::vector<std::string>& inputs,
                                               const FrameSourceOptions& options) {
  options.validate();
  if (inputs.empty()) {
    throw InvalidArgument("no input given; name image files, folders, videos or camera:N");
  }
  std::vector<std::unique_ptr<internal::Segment>> segments;
  std::vector<std::filesystem::path> pending_images;
  const auto flush_images = [&] {
    if (pending_images.empty()) return;
    segments.push_back(internal::make_image_segment(std::move(pending_images), options.images_fps));
    pending_images.clear();
  };
  for (const std::string& input : inputs) {
    if (names_camera(input)) {
      flush_images();
      segments.push_back(internal::open_camera_segment(parse_camera_device(input)));
      continue;
    }
    const std::filesystem::path path(input);
    std::error_code error;
    if (!std::filesystem::exists(path, error)) {
      throw IoError("input '" + input + "' does not exist; check the path");
    }
    if (std::filesystem::is_directory(path, error)) {
      const std::vector<std::filesystem::path> images = images_in_folder(path);
      pending_images.insert(pending_images.end(), images.begin(), images.end());
    } else if (is_image_file(path)) {
      pending_images.push_back(path);
    } else {
      flush_images();
      std::unique_ptr<internal::Segment> video = internal::open_video_segment(path);
      if (!video) {
        throw IoError("input '" + input +
                      "' is neither an image (.png, .jpg, ...) nor a video OpenCV can open; "
                      "check the file or convert it (e.g. to .mp4)");
      }
      segments.push_back(std::move(video));
    }
  }
  flush_images();
  return std::make_unique<SequenceSource>(std::move(segments), options);
}

}  // namespace waymark
