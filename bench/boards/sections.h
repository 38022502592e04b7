#pragma once
// The ChArUco benchmark's sections (bench/README.md, "ChArUco boards"). Both render their own
// seeded partly visible views (sim/charuco_calibration_views.h) in-process, run waymark and
// OpenCV 4.6 on the same images, print Markdown to `out` and return their JSON.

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

}  // namespace waymark::bench
