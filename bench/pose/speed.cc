// Section 4: what solving costs against detecting: waymark's solve_marker_pose on every marker of
// a frame against MarkerDetector::detect on the frame, 6 markers at 1280x720.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <vector>

#include <waymark/core/camera.h>
#include <waymark/core/image_view.h>
#include <waymark/detect/marker_detector.h>
#include <waymark/pose/marker_pose.h>
#include <waymark/sim/marker_views.h>

#include "sections.h"
#include "statistics.h"

namespace waymark::bench {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

}  // namespace

nlohmann::json run_speed(Mode mode, std::uint64_t seed, int repeats, std::ostream& out) {
  MarkerViewSpec spec;
  spec.width_px = 1280;
  spec.height_px = 720;
  spec.families = {"apriltag_36h11"};
  spec.markers_per_image = 6;
  spec.min_side_px = 40;
  spec.max_side_px = 120;
  spec.max_tilt_deg = 50;
  spec.stressors.noise_sigma_grey = 2;
  const int frames = mode == Mode::kFull ? 30 : mode == Mode::kQuick ? 8 : 1;
  const Camera camera =
      Camera::from_horizontal_fov_deg(spec.horizontal_fov_deg, spec.width_px, spec.height_px);
  MarkerDetectorOptions options;
  options.families = spec.families;
  const MarkerDetector detector(options);

  std::vector<double> detect_ms, solve_ms, ratios;
  int solved = 0;
  std::cerr << "speed: " << frames << " frames\n";
  for (int f = 0; f < frames; ++f) {
    const MarkerView view = random_marker_view(spec, frame_seed(seed, 4, 0, f));
    std::vector<MarkerDetection> detections;
    std::vector<double> d_ms, s_ms;
    for (int r = 0; r < repeats; ++r) {
      const Clock::time_point start = Clock::now();
      detections = detector.detect(view_of(view.rendered.gray));
      d_ms.push_back(ms_since(start));
    }
    double sink = 0;  // keeps the solves from being optimised away
    for (int r = 0; r < repeats; ++r) {
      const Clock::time_point start = Clock::now();
      for (const MarkerDetection& d : detections) {
        sink +=
            solve_marker_pose(camera, d.corners_px, spec.marker_side_m).best.reprojection_rms_px;
      }
      s_ms.push_back(ms_since(start));
    }
    if (sink < 0) std::cerr << sink;
    solved += static_cast<int>(detections.size());
    detect_ms.push_back(median(d_ms));
    solve_ms.push_back(median(s_ms));
    ratios.push_back(solve_ms.back() / detect_ms.back());
  }
  double solve_total_ms = 0;
  for (double ms : solve_ms) solve_total_ms += ms;
  const double per_marker_us = solved > 0 ? 1000 * solve_total_ms / solved : std::nan("");
  out << "## 4. Speed: solving every marker's pose against detecting the frame\n\n"
      << frames << " frames of 1280x720 with " << spec.markers_per_image
      << " apriltag_36h11 markers (40-120 px, tilt 0-50 deg, noise 2 grey levels), waymark "
         "single-threaded: MarkerDetector::detect (default options) on the frame, and "
         "solve_marker_pose (default options: both refined solutions, the ambiguity test, the "
         "covariance) on every marker it found; each the median of "
      << repeats
      << " timed runs per frame. `ratio`: the median over the frames of solve / detect.\n\n"
      << "| markers solved | detect ms per frame | solve ms per frame | solve us per marker | "
         "ratio solve / detect |\n"
      << "| --- | --- | --- | --- | --- |\n"
      << "| " << solved << "/" << frames * spec.markers_per_image << " | "
      << fixed(median(detect_ms), 3) << " | " << fixed(median(solve_ms), 3) << " | "
      << fixed(per_marker_us, 1) << " | " << fixed(median(ratios), 3) << " |\n\n"
      << std::flush;
  return {{"frames", frames},
          {"markers", frames * spec.markers_per_image},
          {"solved", solved},
          {"detect_median_ms", median(detect_ms)},
          {"solve_median_ms", median(solve_ms)},
          {"solve_mean_us_per_marker", per_marker_us},
          {"ratio_solve_to_detect_median", median(ratios)},
          {"detect_ms", detect_ms},
          {"solve_ms", solve_ms}};
}

}  // namespace waymark::bench
