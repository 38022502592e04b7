// Turning the image by 90-degree steps turns every detection with it: the same markers, each
// corner k at the turned position of the unturned corner k (corners are the marker's own, not the
// image's).
#include <waymark/detect/marker_detector.h>

#include <functional>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include <waymark/sim/marker_views.h>

namespace waymark {
namespace {

struct Turn {
  const char* name;
  cv::RotateFlags flag;
  // Where pixel (x, y) of a W x H image lands.
  std::function<Eigen::Vector2d(const Eigen::Vector2d&, int width, int height)> map;
};

TEST(MarkerDetectorRotation, QuarterTurnsPermuteCornersConsistently) {
  MarkerViewSpec spec;
  spec.families = {"apriltag_36h11", "aruco_4x4_50", "apriltag_41h12"};
  spec.markers_per_image = 6;
  spec.min_side_px = 30;
  spec.max_side_px = 60;
  spec.max_tilt_deg = 45;
  const MarkerView view = random_marker_view(spec, 4242);
  MarkerDetectorOptions options;
  options.families = spec.families;
  const MarkerDetector detector(options);
  const cv::Mat& gray = view.rendered.gray;
  const std::vector<MarkerDetection> upright = detector.detect(view_of(gray));
  ASSERT_EQ(upright.size(), view.markers.size());

  const Turn turns[] = {
      {"90 cw", cv::ROTATE_90_CLOCKWISE,
       [](const Eigen::Vector2d& p, int, int h) { return Eigen::Vector2d(h - 1 - p.y(), p.x()); }},
      {"180", cv::ROTATE_180,
       [](const Eigen::Vector2d& p, int w, int h) {
         return Eigen::Vector2d(w - 1 - p.x(), h - 1 - p.y());
       }},
      {"90 ccw", cv::ROTATE_90_COUNTERCLOCKWISE,
       [](const Eigen::Vector2d& p, int w, int) { return Eigen::Vector2d(p.y(), w - 1 - p.x()); }},
  };
  for (const Turn& turn : turns) {
    SCOPED_TRACE(turn.name);
    cv::Mat turned;
    cv::rotate(gray, turned, turn.flag);
    const std::vector<MarkerDetection> detections = detector.detect(view_of(turned));
    ASSERT_EQ(detections.size(), upright.size());
    for (const MarkerDetection& before : upright) {
      const MarkerDetection* after = nullptr;
      for (const MarkerDetection& d : detections) {
        if (d.family == before.family && d.id == before.id) after = &d;
      }
      ASSERT_NE(after, nullptr) << before.family->name() << " id " << before.id << " lost";
      for (int k = 0; k < 4; ++k) {
        const Eigen::Vector2d expected = turn.map(before.corners_px[k], gray.cols, gray.rows);
        // The same corner to within the corners' own accuracy: the pattern fit samples a skewed
        // lattice of the pixels (pattern_refinement.cc), which a quarter turn does not map onto
        // itself, and moves the fitted corners of 30-60 px markers by up to 0.06 px.
        EXPECT_LT((after->corners_px[k] - expected).norm(), 0.1)
            << before.family->name() << " id " << before.id << " corner " << k;
      }
    }
  }
}

}  // namespace
}  // namespace waymark
