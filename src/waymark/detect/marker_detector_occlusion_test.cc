// Part of the border covered (sim/marker_views.h, MarkerStressors::occluded_border_fraction): the
// markers are found with exact corners, and the stage that used to lose most of them is checked on
// its own: a light occluder cuts the black ring, and the segmentation must still give the quad.
#include <waymark/detect/marker_detector.h>

#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <waymark/detect/internal/quad_candidates.h>
#include <waymark/sim/marker_views.h>

namespace waymark {
namespace {

// Seeded views of four markers of 40..80 px, each with 10 % of its black ring covered by a dark
// or a light occluder over one side or one corner. Before the segmentation bridged a ring cut by
// a light occluder and preferred side lines close to their points, 32 of these 48 markers were
// found; now 46. A marker is either found with every corner within 0.5 px or not reported.
TEST(MarkerDetectorOcclusion, MarkersWithATenthOfTheBorderCoveredAreFoundWithExactCorners) {
  MarkerViewSpec spec;
  spec.markers_per_image = 4;
  spec.min_side_px = 40;
  spec.max_side_px = 80;
  spec.stressors.noise_sigma_grey = 1.5;
  spec.stressors.occluded_border_fraction = 0.10;
  MarkerDetectorOptions options;
  options.families = spec.families;
  const MarkerDetector detector(options);
  int markers = 0;
  int found = 0;
  for (int v = 0; v < 12; ++v) {
    const MarkerView view = random_marker_view(spec, 851 + static_cast<std::uint64_t>(v));
    const std::vector<MarkerDetection> detections = detector.detect(view_of(view.rendered.gray));
    std::vector<bool> matched(detections.size(), false);
    for (const MarkerTruth& truth : view.markers) {
      ++markers;
      for (std::size_t i = 0; i < detections.size(); ++i) {
        if (matched[i] || detections[i].id != truth.id) continue;
        matched[i] = true;
        ++found;
        double worst_px = 0;
        for (int k = 0; k < 4; ++k) {
          worst_px = std::max(worst_px, (detections[i].corners_px[k] - truth.corners_px[k]).norm());
        }
        EXPECT_LT(worst_px, 0.5) << "view " << v << ", id " << truth.id;
        break;
      }
    }
    EXPECT_EQ(std::count(matched.begin(), matched.end(), false), 0) << "view " << v;
  }
  EXPECT_GE(found, 0.9 * markers) << found << " of " << markers << " found";
}

// A black square of 64 px (a ring 8 px deep round a black-and-white inside, as a marker's border
// and data cells) on paper, with a light patch over one part of the ring, as a light occluder:
// the ring is cut through, so the dark blob's boundary runs in through the gap and round the
// inside. The segmentation must still give the square's quad, its corners where the square's are.
TEST(MarkerDetectorOcclusion, SegmentationBridgesARingCutByALightOccluder) {
  constexpr int kSize = 160;
  constexpr int kLo = 48;
  constexpr int kHi = 112;  // the square covers pixels kLo..kHi-1
  const struct {
    std::string what;
    std::vector<cv::Rect> patches;
  } cuts[] = {
      {"top side", {cv::Rect(70, kLo, 22, 8)}},
      {"top right corner", {cv::Rect(kHi - 15, kLo, 15, 8), cv::Rect(kHi - 8, kLo, 8, 15)}}};
  for (const auto& cut : cuts) {
    SCOPED_TRACE(cut.what);
    cv::Mat gray(kSize, kSize, CV_8UC1, cv::Scalar(220));
    gray(cv::Rect(kLo, kLo, kHi - kLo, kHi - kLo)).setTo(25);
    // The inside: white cells reaching the ring, a black cell at the centre and two joined to the
    // ring at the bottom left.
    gray(cv::Rect(kLo + 8, kLo + 8, kHi - kLo - 16, kHi - kLo - 16)).setTo(220);
    gray(cv::Rect(72, 72, 16, 16)).setTo(25);
    gray(cv::Rect(kLo + 8, kHi - 24, 32, 16)).setTo(25);
    for (const cv::Rect& patch : cut.patches) gray(patch).setTo(235);
    cv::GaussianBlur(gray, gray, cv::Size(), 0.7);
    const std::vector<internal::QuadCandidate> candidates =
        internal::find_quad_candidates(gray, internal::QuadSearch{});
    // The square's edges lie between pixels: its corners are half a pixel outside its pixels.
    const std::array<Eigen::Vector2d, 4> truth = {
        Eigen::Vector2d(kLo - 0.5, kLo - 0.5), Eigen::Vector2d(kHi - 0.5, kLo - 0.5),
        Eigen::Vector2d(kHi - 0.5, kHi - 0.5), Eigen::Vector2d(kLo - 0.5, kHi - 0.5)};
    bool square_found = false;
    for (const internal::QuadCandidate& candidate : candidates) {
      if (!candidate.dark_inside) continue;
      double worst_px = 0;
      for (const Eigen::Vector2d& corner : truth) {
        double nearest = 1e9;
        for (const Eigen::Vector2d& c : candidate.corners_px) {
          nearest = std::min(nearest, (c - corner).norm());
        }
        worst_px = std::max(worst_px, nearest);
      }
      if (worst_px < 1.0) square_found = true;
    }
    EXPECT_TRUE(square_found) << candidates.size() << " candidates, none the square";
  }
}

}  // namespace
}  // namespace waymark
