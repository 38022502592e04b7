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
  int wrong = 0;      // detections of no tag in view, or with a corner further off
  int wrong_ids = 0;  // of those, detections of no tag in view
};

Count count_tags(const MarkerObjectViewSpec& spec, int views, std::uint64_t seed,
                 const MarkerDetectorOptions& options = {}) {
  const MarkerDetector detector(options);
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
    for (std::size_t i = 0; i < detections.size(); ++i) {
      if (matched[i]) continue;
      ++count.wrong;
      const bool in_view = std::any_of(view.tags.begin(), view.tags.end(), [&](const ObjectTag& t) {
        return t.marker.id == detections[i].id;
      });
      if (!in_view) ++count.wrong_ids;
    }
  }
  return count;
}

// Clean light, tags of 30-80 px with a quarter to half a cell of paper to the face's edge.
MarkerObjectViewSpec clean_narrow_margins() {
  MarkerObjectViewSpec spec;
  spec.conditions = MarkerObjectViewSpec::Conditions::kClean;
  spec.min_margin_cells = 0.25;
  spec.max_margin_cells = 0.5;
  spec.min_side_px = 30;
  spec.max_side_px = 80;
  return spec;
}

// Margins of a quarter to half a cell, clean light: the side profiles that reach a cell out from
// the border cross the narrow paper into the face beyond, and are cut at the paper's peak
// (edge_refinement.h); without that, refinement loses the tags whose quad and code are fine
// (10 of 54 found within 2 px; 26 with it). The others are lost in segmentation, where the border
// and a darker face beyond the paper make one blob.
TEST(MarkerDetectorObjects, TagsWithAQuarterCellOfPaperToTheFaceEdge) {
  const MarkerObjectViewSpec spec = clean_narrow_margins();
  const Count count = count_tags(spec, 12, 7001);
  EXPECT_GE(count.found, 0.45 * count.tags) << count.found << " of " << count.tags;
  EXPECT_EQ(count.wrong, 0);
}

// The same tags, over twice the views, with the border cut from what lies beyond the paper where
// the image shows the paper as a light ridge (MarkerDetectorOptions::cut_blob_necks): 59 -> 68 of
// 111 found within 2 px. On other seeds a few found this way have a corner 2..3 px off (2 of 102
// over 12 views from each of 8001, 9001, 10001), where a side still runs partly along the paper's
// edge; none here.
TEST(MarkerDetectorObjects, TagsWithAQuarterCellOfPaperCutFromTheFaceBeyond) {
  const MarkerObjectViewSpec spec = clean_narrow_margins();
  MarkerDetectorOptions options;
  options.cut_blob_necks = true;
  const Count count = count_tags(spec, 24, 7001, options);
  EXPECT_GE(count.found, 0.58 * count.tags) << count.found << " of " << count.tags;
  EXPECT_EQ(count.wrong_ids, 0);
  EXPECT_LE(count.wrong, 1);
}

}  // namespace
}  // namespace waymark
