// The small markers of ChArUco boards in phone-style photos (sim/charuco_views.h, kPhone: cells of
// about 3 px, half the views in soft focus, sharpening, JPEG): what OpenCV's ChArUco tutorial
// photos show. In soft focus one threshold cannot read the cells; they are read through a fitted
// blur (detect/internal/blurred_cells.h) and confirmed by the fit of the whole pattern.
#include <waymark/detect/marker_detector.h>

#include <algorithm>
#include <string>

#include <gtest/gtest.h>

#include <waymark/sim/charuco_views.h>

namespace waymark {
namespace {

TEST(MarkerDetectorCharuco, SmallSoftMarkersOfPhonePhotosAreRead) {
  CharucoViewSpec spec;
  spec.min_marker_fraction = 0.5;
  MarkerDetectorOptions options;
  options.families = {std::string(spec.board.family)};
  const MarkerDetector detector(options);
  int markers = 0;
  int found = 0;
  int wrong = 0;
  for (int view = 1; view <= 20; ++view) {
    const CharucoView v = random_charuco_view(spec, 7000 + view);
    const std::vector<MarkerDetection> detections = detector.detect(view_of(v.rendered.gray));
    for (const MarkerDetection& d : detections) {
      const auto truth = std::find_if(v.markers.begin(), v.markers.end(),
                                      [&](const MarkerTruth& t) { return t.id == d.id; });
      double worst_px = 1e9;
      if (truth != v.markers.end()) {
        worst_px = 0;
        for (int k = 0; k < 4; ++k) {
          worst_px = std::max(worst_px, (d.corners_px[k] - truth->corners_px[k]).norm());
        }
      }
      if (worst_px < 2) {
        ++found;
      } else {
        ++wrong;
      }
    }
    markers += static_cast<int>(v.markers.size());
  }
  // 333 of 340 read (OpenCV 4.6's detectMarkers at its defaults: 317); 322 before the reading
  // through blur.
  EXPECT_GE(found, 328) << found << " of " << markers;
  EXPECT_EQ(wrong, 0);
}

}  // namespace
}  // namespace waymark
