#pragma once
// The ChArUco benchmark's sections (bench/README.md, "ChArUco boards"). The first two render
// their own seeded partly visible views (sim/charuco_calibration_views.h) in-process, the third
// reads OpenCV's tutorial photos; each runs waymark and OpenCV 4.6 on the same images, prints
// Markdown to `out` and returns its JSON.

#include <cstdint>
#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include <waymark/sim/charuco_calibration_views.h>

#include "harness_main.h"

namespace waymark::bench {

// The board and camera of both sections: charuco:9x6:30mm:22.5mm:aruco_6x6_250 (40 inner
// corners) seen by a 1280x720 camera with barrel distortion (k1 -0.25, k2 0.08).
CharucoCalibrationViewSpec bench_view_spec();

// 1. Corners per view: found, error against the renderer's truth, time; per method.
nlohmann::json run_corners(Mode mode, std::uint64_t seed, int repeats, std::ostream& out);
// 2. Calibration from sets of 20 views: fx, fy, cx, cy errors of waymark's calibration and of
// cv::aruco::calibrateCameraCharuco, each on its own corners.
nlohmann::json run_calibration(Mode mode, std::uint64_t seed, std::ostream& out);
// 3. Corners on OpenCV's four ChArUco tutorial photos (the same in every mode): corners and ids
// per method, waymark's distance to OpenCV's and to cv::cornerSubPix started from its corners,
// homography residuals, time. Throws IoError when a photo cannot be read.
nlohmann::json run_photos(int repeats, std::ostream& out);

}  // namespace waymark::bench
