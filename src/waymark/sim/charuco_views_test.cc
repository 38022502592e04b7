#include <waymark/sim/charuco_views.h>

#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <waymark/core/camera.h>
#include <waymark/core/error.h>
#include <waymark/sim/printed_square_test.h>

namespace waymark {
namespace {

using test::grey_at;
using test::Quad;
using test::square_point;

CharucoViewSpec clean_spec() {
  CharucoViewSpec spec;
  spec.conditions = CharucoViewSpec::Conditions::kClean;
  spec.background = MarkerViewSpec::BackgroundKind::kUniform;
  return spec;
}

TEST(CharucoViews, SameSeedGivesTheSameViewAndOtherSeedsDiffer) {
  const CharucoViewSpec spec;  // phone conditions, mixed background
  const CharucoView a = random_charuco_view(spec, 11);
  const CharucoView b = random_charuco_view(spec, 11);
  const CharucoView c = random_charuco_view(spec, 12);
  EXPECT_EQ(cv::countNonZero(a.rendered.gray != b.rendered.gray), 0);
  EXPECT_GT(cv::countNonZero(a.rendered.gray != c.rendered.gray), 0);
  ASSERT_EQ(a.markers.size(), 17u);
  for (std::size_t i = 0; i < a.markers.size(); ++i) {
    EXPECT_EQ(a.markers[i].corners_px[1], b.markers[i].corners_px[1]);
  }
}

// Every marker is in the side range, in id order, at the projection of the print's keypoints,
// and the image shows it there: its cells as the dictionary has them, its black border, and
// white paper between it and the black squares.
TEST(CharucoViews, TruthMatchesTheImage) {
  CharucoViewSpec spec = clean_spec();
  spec.min_side_px = 36;
  spec.max_side_px = 48;
  spec.width_px = 1280;
  spec.height_px = 720;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const CharucoView view = random_charuco_view(spec, seed);
    ASSERT_EQ(view.markers.size(), 17u);
    EXPECT_GE(view.marker_fraction, spec.min_marker_fraction);
    EXPECT_LE(view.marker_fraction, spec.max_marker_fraction);
    const TargetTruth& truth = view.rendered.truth.front();
    const cv::Mat& gray = view.rendered.gray;
    for (std::size_t i = 0; i < view.markers.size(); ++i) {
      const MarkerTruth& m = view.markers[i];
      EXPECT_EQ(m.id, static_cast<int>(i));
      EXPECT_EQ(m.family->name(), "aruco_6x6_250");
      EXPECT_GE(m.side_px, spec.min_side_px);
      EXPECT_LE(m.side_px, spec.max_side_px);
      EXPECT_LE(m.tilt_deg, spec.max_tilt_deg + 1e-6);
      for (int k = 0; k < 4; ++k) {
        EXPECT_EQ(m.corners_px[k], truth.keypoints_px[4 * i + k]);
        EXPECT_TRUE(truth.keypoint_visible[4 * i + k]);
      }
      const std::uint64_t code = m.family->code(m.id);
      for (int y = 0; y < 8; ++y) {
        for (int x = 0; x < 8; ++x) {
          const int grey = grey_at(gray, square_point(m.corners_px, (x + 0.5) / 8, (y + 0.5) / 8));
          if (m.family->is_white(code, {x, y})) {
            EXPECT_GT(grey, 200) << "seed " << seed << " marker " << i << " cell " << x << "," << y;
          } else {
            EXPECT_LT(grey, 55) << "seed " << seed << " marker " << i << " cell " << x << "," << y;
          }
        }
      }
      // The gap to the black squares is at least one cell at a fraction of 0.8.
      EXPECT_GT(grey_at(gray, square_point(m.corners_px, 0.5, -0.4 / 8)), 200);
      EXPECT_GT(grey_at(gray, square_point(m.corners_px, 1 + 0.4 / 8, 0.5)), 200);
    }
  }
}

TEST(CharucoViews, BadSpecsAreRejected) {
  const auto rejects = [](auto change) {
    CharucoViewSpec spec = clean_spec();
    change(spec);
    EXPECT_THROW(random_charuco_view(spec, 1), InvalidArgument);
  };
  rejects([](CharucoViewSpec& s) { s.board.family = "aruco_4x4_9"; });
  rejects([](CharucoViewSpec& s) { s.max_marker_fraction = 1.0; });
  rejects([](CharucoViewSpec& s) { s.min_side_px = 30, s.max_side_px = 20; });
  rejects([](CharucoViewSpec& s) { s.max_tilt_deg = 85; });
  rejects([](CharucoViewSpec& s) { s.background = MarkerViewSpec::BackgroundKind::kPhoto; });
  // Cannot fit: markers of 200 px make the board larger than the image.
  rejects([](CharucoViewSpec& s) { s.min_side_px = 200, s.max_side_px = 210; });
}

}  // namespace
}  // namespace waymark
