#include <waymark/io/internal/frame_segments.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <new>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <opencv2/videoio/registry.hpp>

#include <waymark/core/error.h>
#include <waymark/core/image_view.h>
#include <waymark/io/internal/decoder_messages.h>

namespace waymark::internal {
namespace {

// Whether a decoder's messages say that the picture is not whole. libjpeg warns when data ends
// early or cannot be decoded ("Premature end of JPEG file", "Corrupt JPEG data: premature end
// of data segment") and fills the rest with grey; "extraneous bytes before marker" is sloppy
// writing around a picture that still decodes whole, and libpng's warnings (e.g. about an
// incorrect sRGB profile) concern metadata, not pixels.
bool reports_damage(const std::string& messages) {
  std::size_t start = 0;
  while (start < messages.size()) {
    std::size_t end = messages.find("; ", start);
    if (end == std::string::npos) end = messages.size();
    const std::string_view message(messages.data() + start, end - start);
    const bool harmless = message.starts_with("libpng warning") ||
                          message.find("extraneous bytes before marker") != std::string::npos;
    if (!harmless) return true;
    start = end + 2;
  }
  return false;
}

// OpenCV hands a file with DICOM's mark ("DICM" after a 128-byte preamble) to GDCM whatever
// its name, and Debian's GDCM aborts the process on a malformed one with a failed assert(), which
// no handler can catch. waymark reads none of DICOM's medical images, so such a file is refused
// before OpenCV sees it.
bool carries_dicom_mark(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  char head[132] = {};
  in.read(head, sizeof head);
  return in.gcount() == sizeof head && std::string_view(head + 128, 4) == "DICM";
}

class ImageSegment : public Segment {
 public:
  ImageSegment(std::vector<std::filesystem::path> images, double images_fps)
      : images_(std::move(images)), images_fps_(images_fps) {}

  bool skip() override {
    if (position_ >= images_.size()) return false;
    ++position_;
    return true;
  }

  std::optional<Frame> read() override {
    if (position_ >= images_.size()) return std::nullopt;
    const std::filesystem::path& path = images_[position_];
    Frame frame;
    frame.source = path.string();
    frame.time_s = static_cast<double>(position_) / images_fps_;
    ++position_;
    if (carries_dicom_mark(path)) {
      frame.error = "image '" + path.string() +
                    "' is a DICOM file, which waymark does not read; convert it to PNG first";
      return frame;
    }
    bool out_of_memory = false;
    const std::string messages = decoder_messages_of([&] {
      try {
        // ANYCOLOR keeps gray images gray and gives BGR otherwise, always 8-bit, with the EXIF
        // orientation applied as every image viewer does.
        frame.image = cv::imread(path.string(), cv::IMREAD_ANYCOLOR);
      } catch (const cv::Exception&) {
        frame.image.release();
      } catch (const std::bad_alloc&) {
        frame.image.release();
        out_of_memory = true;
      }
    });
    if (out_of_memory) {
      frame.error = "image '" + path.string() + "' is too large to decode in the memory available";
    } else if (frame.image.empty()) {
      frame.error = "image '" + path.string() +
                    "' cannot be read: it is corrupt, truncated, not readable by this user or "
                    "not an image OpenCV can decode" +
                    (messages.empty() ? "" : " (" + messages + ")");
    } else if (reports_damage(messages)) {
      frame.image.release();
      frame.error = "image '" + path.string() + "' is damaged: " + messages;
    } else if (static_cast<double>(frame.image.cols) * frame.image.rows > kMaxImagePixels) {
      frame.error = "image '" + path.string() + "' is " + std::to_string(frame.image.cols) + "x" +
                    std::to_string(frame.image.rows) +
                    " px, more than waymark reads (100 megapixels); shrink it first";
      frame.image.release();
    }
    return frame;
  }

 private:
  std::vector<std::filesystem::path> images_;
  double images_fps_;
  std::size_t position_ = 0;
};

// One backend when OpenCV has it, rather than trying them all: FFmpeg reads nearly every
// video container and reports real timestamps, V4L2 drives every Linux camera. Trying every
// backend (GStreamer, image sequences, FireWire, ...) on an input that cannot be opened takes
// most of a second, floods the log and leaks memory inside some of them.
int preferred_backend(const std::vector<cv::VideoCaptureAPIs>& available,
                      cv::VideoCaptureAPIs wanted) {
  for (const cv::VideoCaptureAPIs api : available) {
    if (api == wanted) return wanted;
  }
  return cv::CAP_ANY;
}

class VideoSegment : public Segment {
 public:
  // Check opened() before use. cv::VideoCapture is opened in place: it is not safely movable.
  explicit VideoSegment(std::filesystem::path path) : path_(std::move(path)) {
    try {
      capture_.open(path_.string(),
                    preferred_backend(cv::videoio_registry::getStreamBackends(), cv::CAP_FFMPEG));
    } catch (const cv::Exception&) {
      capture_.release();
    }
    if (capture_.isOpened()) fps_ = capture_.get(cv::CAP_PROP_FPS);
  }

  bool opened() const { return capture_.isOpened(); }

  bool skip() override {
    if (!capture_.grab()) return false;
    ++frame_number_;
    return true;
  }

  std::optional<Frame> read() override {
    Frame frame;
    if (!capture_.read(frame.image) || frame.image.empty()) return std::nullopt;
    frame.source = path_.string() + "#" + std::to_string(frame_number_);
    frame.time_s = timestamp_s();
    ++frame_number_;
    return frame;
  }

 private:
  // The container's timestamp of the frame just read, counted from the first frame. Some files
  // stamp their first frame a frame period late (opencv-doc's Megamind.avi: 41.7 ms at 23.976
  // fps), so the first frame's stamp is the origin. Backends that do not report a stamp give 0
  // (or garbage), as FFmpeg does for the last frame of such files; then the frame goes as many
  // nominal periods after the last one read as frames were grabbed since.
  double timestamp_s() {
    const double ms = capture_.get(cv::CAP_PROP_POS_MSEC);
    const bool reported = std::isfinite(ms) && ms >= 0 && (ms > 0 || frame_number_ == 0);
    double time_s = 0;
    if (frame_number_ == 0) {
      first_stamp_s_ = reported ? ms / 1000.0 : 0.0;
    } else if (reported && ms / 1000.0 - first_stamp_s_ > previous_time_s_) {
      time_s = ms / 1000.0 - first_stamp_s_;
    } else {
      const int periods = frame_number_ - previous_frame_number_;
      time_s = previous_time_s_ + (fps_ > 0 ? periods / fps_ : 0.0);
    }
    previous_time_s_ = time_s;
    previous_frame_number_ = frame_number_;
    return time_s;
  }

  cv::VideoCapture capture_;
  std::filesystem::path path_;
  double fps_ = 0;
  int frame_number_ = 0;
  double first_stamp_s_ = 0;
  double previous_time_s_ = 0;
  int previous_frame_number_ = 0;
};

class CameraSegment : public Segment {
 public:
  explicit CameraSegment(int device)
      : name_(std::string(kCameraInputPrefix) + std::to_string(device)) {
    try {
      capture_.open(device,
                    preferred_backend(cv::videoio_registry::getCameraBackends(), cv::CAP_V4L2));
    } catch (const cv::Exception&) {
      capture_.release();
    }
    if (!capture_.isOpened()) {
      throw IoError(name_ +
                    " cannot be opened; check that it is connected and not in use by another "
                    "program");
    }
    opened_ = std::chrono::steady_clock::now();
  }

  bool skip() override {
    grab();
    return true;
  }

  std::optional<Frame> read() override {
    Frame frame;
    frame.time_s = grab();
    if (!capture_.retrieve(frame.image) || frame.image.empty()) throw stopped();
    frame.source = name_;
    return frame;
  }

 private:
  // Grabs a frame and returns when, so the time is that of the exposure's arrival, not of the
  // later decoding.
  double grab() {
    if (!capture_.grab()) throw stopped();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - opened_).count();
  }

  IoError stopped() const {
    return IoError(name_ + " stopped delivering frames; check that it is still connected");
  }

  cv::VideoCapture capture_;
  std::string name_;
  std::chrono::steady_clock::time_point opened_;
};

}  // namespace

std::unique_ptr<Segment> make_image_segment(std::vector<std::filesystem::path> images,
                                            double images_fps) {
  return std::make_unique<ImageSegment>(std::move(images), images_fps);
}

std::unique_ptr<Segment> open_video_segment(const std::filesystem::path& video) {
  auto segment = std::make_unique<VideoSegment>(video);
  if (!segment->opened()) return nullptr;
  return segment;
}

std::unique_ptr<Segment> open_camera_segment(int device) {
  return std::make_unique<CameraSegment>(device);
}

}  // namespace waymark::internal
