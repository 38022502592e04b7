#include <waymark/calib/view_detection.h>

#include <optional>
#include <string>
#include <utility>

#include <waymark/calib/calibration_error.h>
#include <waymark/calib/sharpness.h>
#include <waymark/core/error.h>

namespace waymark {
namespace {

// The view of the target in one frame, or nullopt when the frame shows no usable view.
class FrameViewDetector {
 public:
  FrameViewDetector(const CalibrationTarget& target, const ViewDetectorOptions& options) {
    if (const auto* board = std::get_if<Checkerboard>(&target)) {
      checkerboard_.emplace(board->grid(), options.checkerboard);
      corners_in_board_m_ = board->corners_in_board();
      grid_ = board->grid();
    } else {
      charuco_.emplace(std::get<CharucoBoardSpec>(target), options.charuco);
    }
  }

  std::optional<CalibrationView> detect(const Frame& frame) const {
    CalibrationView view;
    view.source = frame.source;
    if (checkerboard_) {
      std::optional<CheckerboardDetection> detection = checkerboard_->detect(view_of(frame.gray));
      if (!detection) return std::nullopt;
      view.corners_px = std::move(detection->corners_px);
      view.corners_in_board_m = corners_in_board_m_;
      view.blur_px = estimate_edge_blur_px(frame.gray, grid_, view.corners_px);
      return view;
    }
    for (const BoardPoint& point : charuco_->detect(view_of(frame.gray)).points) {
      view.corners_px.push_back(point.px);
      view.corners_in_board_m.push_back(point.in_board);
    }
    if (!has_enough_calibration_points(view.corners_in_board_m)) return std::nullopt;
    return view;
  }

 private:
  std::optional<CheckerboardDetector> checkerboard_;
  std::vector<Eigen::Vector3d> corners_in_board_m_;
  CheckerboardGrid grid_;
  std::optional<BoardDetector> charuco_;
};

}  // namespace

void ViewDetectorOptions::validate() const {
  checkerboard.validate();
  charuco.validate();
}

DetectedViews detect_views(FrameSource& source, const CalibrationTarget& target,
                           const ViewDetectorOptions& detector_options,
                           const DetectionProgressCallback& progress, const Camera* camera_for_size,
                           int max_views) {
  if (max_views < 0) {
    throw InvalidArgument("max_views must be >= 0 (0: every frame), got " +
                          std::to_string(max_views));
  }
  detector_options.validate();
  const FrameViewDetector detector(target, detector_options);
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
    std::optional<CalibrationView> view = detector.detect(*frame);
    status.board_found = view.has_value();
    if (view) {
      ++status.views_found;
      out.views.push_back(std::move(*view));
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
    const bool checkerboard = std::holds_alternative<Checkerboard>(target);
    throw CalibrationError(
        "no " + describe(target) + " was found in any of the " +
        std::to_string(status.frames_read) + " frames: " +
        (checkerboard ? "check that --target gives the inner corners (9x6 for a board of 10x7 "
                        "squares) and that the whole board is in view"
                      : "check that --target gives the squares (5x7 for OpenCV's "
                        "CharucoBoard_create(5, 7, ...)), both sides and the family, and that " +
                            std::to_string(kMinCalibrationViewPoints) +
                            " or more chessboard corners, not all in one row, are in view"));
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
