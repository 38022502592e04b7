#include <waymark/calib/view_detection.h>

#include <optional>
#include <string>
#include <utility>

#include <waymark/calib/calibration_error.h>
#include <waymark/calib/sharpness.h>
#include <waymark/core/error.h>

namespace waymark {

DetectedViews detect_views(FrameSource& source, const Checkerboard& board,
                           const CheckerboardDetectorOptions& detector_options,
                           const DetectionProgressCallback& progress, const Camera* camera_for_size,
                           int max_views) {
  if (max_views < 0) {
    throw InvalidArgument("max_views must be >= 0 (0: every frame), got " +
                          std::to_string(max_views));
  }
  const CheckerboardDetector detector(board.grid(), detector_options);
  DetectedViews out;
  std::string first_source;
  DetectionProgress status;
  while (std::optional<Frame> frame = source.next()) {
    if (!frame->error.empty()) {
      out.unreadable_frames.push_back(frame->error);
      ++status.frames_read;
      status.source = frame->source;
      status.board_found = false;
      if (progress) progress(status);
      continue;
    }
    if (camera_for_size != nullptr) check_frame_size(*camera_for_size, *frame);
    if (out.views.empty() && out.frames_without_board.empty()) {
      out.width_px = frame->gray.cols;
      out.height_px = frame->gray.rows;
      first_source = frame->source;
    } else if (frame->gray.cols != out.width_px || frame->gray.rows != out.height_px) {
      throw CalibrationError(
          "image '" + frame->source + "' is " + std::to_string(frame->gray.cols) + "x" +
          std::to_string(frame->gray.rows) + " but '" + first_source + "' is " +
          std::to_string(out.width_px) + "x" + std::to_string(out.height_px) +
          ": a calibration holds for one image size; give only images from the same camera "
          "mode, not resized");
    }
    ++status.frames_read;
    status.source = frame->source;
    const std::optional<CheckerboardDetection> detection = detector.detect(view_of(frame->gray));
    status.board_found = detection.has_value();
    if (detection) {
      ++status.views_found;
      CalibrationView view;
      view.source = frame->source;
      view.corners_px = detection->corners_px;
      view.blur_px = estimate_edge_blur_px(frame->gray, board.grid(), view.corners_px);
      out.views.push_back(std::move(view));
    } else {
      out.frames_without_board.push_back(frame->source);
    }
    if (progress) progress(status);
    if (max_views > 0 && status.views_found >= max_views) break;
  }
  if (status.frames_read == static_cast<int>(out.unreadable_frames.size())) {
    if (!out.unreadable_frames.empty()) {
      throw CalibrationError("no frame could be read: " + out.unreadable_frames.front());
    }
    throw CalibrationError(
        "the inputs hold no frames: give image files, a folder of images or "
        "a video");
  }
  if (out.views.empty()) {
    throw CalibrationError("no complete checkerboard of " + board.grid().describe() +
                           " was found in any of the " + std::to_string(status.frames_read) +
                           " frames: check that --target gives the inner corners (9x6 for a "
                           "board of 10x7 squares) and that the whole board is in view");
  }
  return out;
}

void write_unreadable_frames(std::ostream& out, const std::vector<std::string>& messages) {
  if (messages.empty()) return;
  out << "could not read " << messages.size() << " frames:\n";
  for (const std::string& message : messages) out << "  " << message << "\n";
}

void check_frame_size(const Camera& camera, const Frame& frame) {
  if (camera.width_px() != frame.gray.cols || camera.height_px() != frame.gray.rows) {
    throw InvalidArgument("the camera file is for " + std::to_string(camera.width_px()) + "x" +
                          std::to_string(camera.height_px()) + " images but " + frame.source +
                          " is " + std::to_string(frame.gray.cols) + "x" +
                          std::to_string(frame.gray.rows) +
                          "; use the calibration made at this resolution");
  }
}

}  // namespace waymark
