// Tags printed on the faces of boxes (sim/marker_object_views.h): the paper ends a fraction of a
// cell beyond the printed square, and beyond it lies another face, darker or lighter, or the
// background.
#include <waymark/detect/marker_detector.h>

#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include <waymark/sim/marker_object_views.h>

namespace waymark {
namespace {

// Corners within this of the truth (px): a narrow margin's side is measured from the paper's
// peak where the face beyond is darker, which on tags tilted by 60 degrees and more leaves the
// side up to 1.6 px in (the paper is then under a pixel wide).
constexpr double kTolerancePx = 2.0;

struct Count {
  int tags = 0;
  int found = 0;
  int wrong = 0;  // detections of no tag in view, or with a corner further off
};

Count count_tags(const MarkerObjectViewSpec& spec, int views, std::uint64_t seed) {
  const MarkerDetector detector;
  Count count;
  for (int v = 0; v < views; ++v) {
    const MarkerObjectView view =
        random_marker_object_view(spec, seed + static_cast<std::uint64_t>(v));
    const std::vector<MarkerDetection> detections = detector.detect(view_of(view.rendered.gray));
    std::vector<bool> matched(detections.size(), false);
    for (const ObjectTag& tag : view.tags) {
      ++count.tags;
      for (std::size_t i = 0; i < detections.size(); ++i) {
        const MarkerDetection& d = detections[i];
        if (matched[i] || d.id != tag.marker.id) continue;
        double worst = 0;
        for (int k = 0; k < 4; ++k) {
          worst = std::max(worst, (d.corners_px[k] - tag.marker.corners_px[k]).norm());
        }
        if (worst > kTolerancePx) continue;
        matched[i] = true;
        ++count.found;
        break;
      }
    }
    count.wrong += static_cast<int>(std::count(matched.begin(), matched.end(), false));
  }
  return count;
}

// Margins of a quarter to half a cell, clean light: the side profiles that reach a cell out from
// the border cross the narrow paper into the face beyond, and are cut at the paper's peak
// (edge_refinement.h); without that, refinement loses the tags whose quad and code are fine
// (10 of 54 found within 2 px; 26 with it). The others are lost in segmentation, where the border
// and a darker face beyond the paper make one blob.
TEST(MarkerDetectorObjects, TagsWithAQuarterCellOfPaperToTheFaceEdge) {
  MarkerObjectViewSpec spec;
  spec.conditions = MarkerObjectViewSpec::Conditions::kClean;
  spec.min_margin_cells = 0.25;
  spec.max_margin_cells = 0.5;
  spec.min_side_px = 30;
  spec.max_side_px = 80;
  const Count count = count_tags(spec, 12, 7001);
  EXPECT_GE(count.found, 0.45 * count.tags) << count.found << " of " << count.tags;
  EXPECT_EQ(count.wrong, 0);
}

}  // namespace
}  // namespace waymark
