#pragma once
// Where frames come from: image files, folders of images, video files and live cameras, all
// behind one interface so that every tool works on each of them alike.

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace waymark {

struct Frame {
  cv::Mat image;  // as decoded: 8-bit BGR (CV_8UC3) or 8-bit gray (CV_8UC1)
  cv::Mat gray;   // CV_8UC1, what detectors use; shares memory with `image` when that is gray
  // Position in the whole input sequence, counting every frame including those `every`
  // skipped, so it names the same frame whatever `every` is. 0-based.
  int index = 0;
  // Timestamp in seconds (see FrameSourceOptions and open_frame_source for where it comes
  // from); results carry this, never the time they were computed.
  double time_s = 0;
  // Where it came from, for messages and results: the image file's path, "video.mp4#17" (the
  // frame number within that video, 0-based) or "camera:0".
  std::string source;
  // Empty when the frame was decoded whole. Otherwise why it was not (an image file that is
  // corrupt, truncated or unreadable, naming the file and what the decoder said); `image` and
  // `gray` are empty then, while index, time_s and source are set as for any frame, so a
  // caller can report it in the frame's place and go on.
  std::string error;
};

class FrameSource {
 public:
  virtual ~FrameSource();
  // The next frame, or nullopt once every input has ended (a live camera does not end). An
  // image that cannot be decoded whole comes as a frame with `error` set. Throws IoError when
  // a camera stops delivering frames.
  virtual std::optional<Frame> next() = 0;
};

struct FrameSourceOptions {
  // Deliver every N-th frame (index 0, N, 2N, ...); skipped images are not decoded and skipped
  // video frames are not converted. Raise it to thin out a long video, e.g. to pick
  // calibration views. >= 1, default 1.
  int every = 1;
  // Frame rate assumed for still images, frames per second: the image at index i has time_s =
  // i / images_fps. The default 30 matches common cameras, so time-based filters tuned for
  // live video behave alike on a folder of frames saved from one. > 0, default 30.
  double images_fps = 30.0;

  // Throws InvalidArgument naming the bad field.
  void validate() const;
};

// Opens the inputs, which play one after another:
//   - an image file (.png .jpg .jpeg .bmp .tif .tiff .webp .pgm .ppm .pbm .pnm .pxm .jp2
//     .exr .hdr .pic .sr .ras, case-insensitive), time_s = index / images_fps; the decoder is
//     chosen by the content, and a DICOM file, whatever its name, comes as a frame with `error`;
//   - a folder: its image files (same extensions, not recursive) sorted by name, other files
//     ignored; timed like image files;
//   - any other file is opened as a video (cv::VideoCapture, with FFmpeg when OpenCV has it),
//     time_s = the container's timestamp of the frame (CAP_PROP_POS_MSEC; frame number / the
//     nominal frame rate with a backend that reports none); a video that breaks off midway
//     ends there, as OpenCV cannot tell a damaged file from its end;
//   - `camera:N` opens camera device N (/dev/videoN through V4L2 when OpenCV has it), time_s =
//   seconds on a steady clock since the camera
//     was opened, read when the frame is grabbed.
// Consecutive image inputs form one sequence. When one input ends and another starts, the
// later input's times are shifted to start 1 / images_fps after the latest time so far, so
// time_s never decreases across the whole sequence.
// All inputs are checked here, before the first frame: a missing path, a folder without
// images, a video or camera that cannot be opened throws IoError naming it; an empty list or
// a malformed `camera:` name throws InvalidArgument, as do invalid options.
std::unique_ptr<FrameSource> open_frame_source(const std::vector<std::string>& inputs,
                                               const FrameSourceOptions& options = {});

// The prefix of a live camera's name, as an input (`camera:N`) and as its frames' `source`.
inline constexpr std::string_view kCameraInputPrefix = "camera:";

// Whether `input` names a live camera (camera:N, well formed or not): its frames never end.
inline bool names_camera(std::string_view input) { return input.starts_with(kCameraInputPrefix); }

}  // namespace waymark
