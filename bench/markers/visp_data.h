#pragma once
// Frames the project did not make: ViSP's AprilTag test images (Debian visp-images-data, GPL-2,
// read in place from /usr/share/visp-images-data/ViSP-images/AprilTag/), with their truth
// converted to waymark's convention (bench/README.md, "Markers", has the formats and checks):
//
// * renders: one image per AprilTag family (tag16h5, tagCircle21h7, tag25h9, tag36h11,
//   tagStandard41h12, tagCustom48h12, tagCircle49h12, tagStandard52h13), five tags each (ids 0..4,
//   ids 3 and 4 half the size), at 640x480 and 1920x1080. Truth at 640x480: ViSP's corner files
//   (libapriltag's own corners); at 1920x1080: ViSP's poses projected with the intrinsics of
//   ViSP's perfApriltagDetection test.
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
