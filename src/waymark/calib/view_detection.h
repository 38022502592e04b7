#pragma once
// Reads frames and detects the calibration target in each, keeping the views that can be used:
// the first stage of both calibrating and checking a calibration. A checkerboard view needs every
// inner corner; a ChArUco view needs the corners has_enough_calibration_points() asks for
// (calib/calibration_view.h), found from the board's markers wherever the board is in view.

#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include <waymark/boards/board_detector.h>
#include <waymark/boards/checkerboard_detector.h>
#include <waymark/calib/calibration_target.h>
#include <waymark/calib/calibration_view.h>
#include <waymark/core/camera.h>
#include <waymark/io/frame_source.h>

namespace waymark {

// Reported after each frame, so a caller can show progress on long inputs.
struct DetectionProgress {
  int frames_read = 0;  // frames looked at so far, this one included
  int views_found = 0;  // of which with a usable view of the target
  std::string source;   // this frame's source
  bool board_found = false;
};
using DetectionProgressCallback = std::function<void(const DetectionProgress&)>;

// The detector of each kind of target; only the target's own is used.
struct ViewDetectorOptions {
  CheckerboardDetectorOptions checkerboard;
  BoardDetectorOptions charuco;

  // Throws InvalidArgument naming the bad field.
  void validate() const;
};

struct DetectedViews {
  // Checkerboard views with blur_px measured; ChArUco views leave it unmeasured (the blur
  // estimate samples 0.35 of a square either side of an edge, which on a ChArUco board
  // reaches into the markers).
  std::vector<CalibrationView> views;
  // Sources of the frames with no board, or with too few of a ChArUco board's corners.
  std::vector<std::string> frames_without_board;
  std::vector<std::string> unreadable_frames;  // why each frame that could not be read failed
  int width_px = 0;                            // the frames' common size
  int height_px = 0;
};

// Detects `target` in every frame of `source`. Throws CalibrationError when the source has no
// frames, when a frame's size differs from the first frame's (naming both) and when no frame
// shows the board (with what to check). A frame that cannot be decoded whole is counted as read
// and listed in unreadable_frames; other read errors of the source propagate (IoError).
// `progress` may be empty. With `camera_for_size`, every frame must have that camera's image
// size: InvalidArgument (naming the frame) as soon as one does not, before it is detected.
// `max_views` > 0 stops reading once that many usable views are found: a camera's frames never
// end. 0 reads every frame. Throws InvalidArgument for invalid detector options.
DetectedViews detect_views(FrameSource& source, const CalibrationTarget& target,
                           const ViewDetectorOptions& detector_options,
                           const DetectionProgressCallback& progress,
                           const Camera* camera_for_size = nullptr, int max_views = 0);

// The report's lines for frames that could not be read, one message each; nothing for none.
void write_unreadable_frames(std::ostream& out, const std::vector<std::string>& messages);

// Throws InvalidArgument unless the frame has the camera's image size: a calibration holds for
// one camera mode. The message names the frame and both sizes.
void check_frame_size(const Camera& camera, const Frame& frame);

}  // namespace waymark
