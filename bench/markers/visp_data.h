#pragma once
// Frames the project did not make: ViSP's AprilTag test images (bench/common/visp_apriltag.h
// reads the images, families, sizes, cameras and poses), with corner truth in waymark's
// convention (bench/README.md, "Markers", has the formats and checks):
//
// * renders: one image per AprilTag family, five tags each, at 640x480 and 1920x1080. Truth at
//   640x480: ViSP's corner files (libapriltag's own corners); at 1920x1080: ViSP's poses
//   projected with the render's camera.
// * photo: AprilTag.pgm (640x480), twelve tag36h11 (ids 8..19) photographed; truth: ViSP's
//   ground_truth_detection.txt (libapriltag's corners on it).
//
// Each frame is searched for its own family only (Frame::families).

#include <vector>

#include "frame_set.h"

namespace waymark::bench {

// The eight renders at width x height: 640x480 or 1920x1080 (InvalidArgument otherwise). Throws
// IoError naming a file that is missing or malformed.
std::vector<Frame> visp_render_frames(int width_px, int height_px);

// The photo AprilTag.pgm. Throws IoError naming a file that is missing or malformed.
std::vector<Frame> visp_photo_frames();

}  // namespace waymark::bench
