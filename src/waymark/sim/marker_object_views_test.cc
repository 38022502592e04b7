#include <waymark/sim/marker_object_views.h>

#include <cmath>
#include <map>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <waymark/core/error.h>
#include <waymark/sim/printed_square_test.h>

namespace waymark {
namespace {

using test::grey_at;
using test::Quad;
using test::square_point;

MarkerObjectViewSpec clean_spec() {
  MarkerObjectViewSpec spec;
  spec.conditions = MarkerObjectViewSpec::Conditions::kClean;
  spec.background = MarkerViewSpec::BackgroundKind::kUniform;
  return spec;
}

TEST(MarkerObjectViews, SameSeedGivesTheSameViewAndOtherSeedsDiffer) {
  MarkerObjectViewSpec spec;  // varied conditions, mixed background
  spec.families = {"apriltag_36h11", "aruco_6x6_250"};
  const MarkerObjectView a = random_marker_object_view(spec, 21);
  const MarkerObjectView b = random_marker_object_view(spec, 21);
  const MarkerObjectView c = random_marker_object_view(spec, 22);
  EXPECT_EQ(cv::countNonZero(a.rendered.gray != b.rendered.gray), 0);
  EXPECT_GT(cv::countNonZero(a.rendered.gray != c.rendered.gray), 0);
  ASSERT_EQ(a.tags.size(), b.tags.size());
  for (std::size_t i = 0; i < a.tags.size(); ++i) {
    EXPECT_EQ(a.tags[i].marker.id, b.tags[i].marker.id);
    EXPECT_EQ(a.tags[i].marker.corners_px[3], b.tags[i].marker.corners_px[3]);
    EXPECT_EQ(a.tags[i].marker.family->name(), spec.families[i % 2]);
  }
}

// Every tag sits where its truth says: its cells as the family has them in ink and the face's
// paper grey, paper of that grey all round it out to the face edge (no other face and no
// shadow over its quiet zone), two or three tags per box, in the ranges asked for, and
// adjacent faces lit 20..70 % apart.
TEST(MarkerObjectViews, TruthMatchesTheImage) {
  MarkerObjectViewSpec spec = clean_spec();
  spec.width_px = 1280;
  spec.height_px = 720;
  spec.min_side_px = 60;
  spec.max_side_px = 120;
  spec.min_margin_cells = 0.8;
  spec.shadow_chance = 1;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const MarkerObjectView view = random_marker_object_view(spec, seed);
    std::map<int, std::vector<double>> paper_by_box;
    for (const ObjectTag& tag : view.tags) {
      const MarkerTruth& m = tag.marker;
      paper_by_box[tag.box].push_back(tag.paper_grey);
      EXPECT_GE(m.side_px, spec.min_side_px);
      EXPECT_LE(m.side_px, spec.max_side_px);
      EXPECT_LE(m.tilt_deg, spec.max_tag_tilt_deg);
      EXPECT_GE(tag.margin_cells, spec.min_margin_cells);
      EXPECT_LE(tag.margin_cells, spec.max_margin_cells);
      for (bool visible : view.rendered.truth[tag.target].keypoint_visible) EXPECT_TRUE(visible);
      if (m.tilt_deg > 50) continue;  // cells too thin across to sample one pixel
      const double paper = tag.paper_grey;
      const std::uint64_t code = m.family->code(m.id);
      const int grid = m.family->grid_cells();
      for (int y = 0; y < grid; ++y) {
        for (int x = 0; x < grid; ++x) {
          const int grey = grey_at(view.rendered.gray,
                                   square_point(m.corners_px, (x + 0.5) / grid, (y + 0.5) / grid));
          if (m.family->is_white(code, {x, y})) {
            EXPECT_NEAR(grey, paper, 3) << "seed " << seed << " id " << m.id;
          } else {
            EXPECT_LT(grey, 0.15 * paper) << "seed " << seed << " id " << m.id;
          }
        }
      }
      // Halfway into the margin (at least 0.8 cells) all round: the face's paper.
      const double out = -0.4 / grid;
      for (int i = 0; i < 16; ++i) {
        const double u = (i % 4 + 0.5) / 4;
        const double s = std::array{u, 1 - out, 1 - u, out}[i / 4];
        const double t = std::array{out, u, 1 - out, 1 - u}[i / 4];
        EXPECT_NEAR(grey_at(view.rendered.gray, square_point(m.corners_px, s, t)), paper, 3)
            << "seed " << seed << " id " << m.id;
      }
    }
    ASSERT_EQ(static_cast<int>(paper_by_box.size()), spec.boxes_per_image);
    for (const auto& [box, papers] : paper_by_box) {
      EXPECT_GE(papers.size(), 2u);
      EXPECT_LE(papers.size(), 3u);
      for (std::size_t i = 0; i < papers.size(); ++i) {
        for (std::size_t j = i + 1; j < papers.size(); ++j) {
          const double difference =
              std::abs(papers[i] - papers[j]) / std::max(papers[i], papers[j]);
          EXPECT_GE(difference, 0.2 - 0.01) << "seed " << seed << " box " << box;
          EXPECT_LE(difference, 0.7 + 0.01) << "seed " << seed << " box " << box;
        }
      }
    }
  }
}

TEST(MarkerObjectViews, SmallTagsSpanTheSideRangeAndTheirTilts) {
  MarkerObjectViewSpec spec = clean_spec();
  spec.min_side_px = 20;
  spec.max_side_px = 40;
  spec.boxes_per_image = 3;
  double lowest_tilt = 90, highest_tilt = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    for (const ObjectTag& tag : random_marker_object_view(spec, seed).tags) {
      EXPECT_GE(tag.marker.side_px, 20);
      EXPECT_LE(tag.marker.side_px, 40);
      EXPECT_GE(tag.margin_cells, 0.25);
      EXPECT_LE(tag.margin_cells, 1.0);
      lowest_tilt = std::min(lowest_tilt, tag.marker.tilt_deg);
      highest_tilt = std::max(highest_tilt, tag.marker.tilt_deg);
    }
  }
  // Faces at right angles: some tags nearly frontal, some very oblique.
  EXPECT_LT(lowest_tilt, 35);
  EXPECT_GT(highest_tilt, 60);
}

TEST(MarkerObjectViews, BadSpecsAreRejected) {
  const auto rejects = [](auto change) {
    MarkerObjectViewSpec spec = clean_spec();
    change(spec);
    EXPECT_THROW(random_marker_object_view(spec, 1), InvalidArgument);
  };
  rejects([](MarkerObjectViewSpec& s) { s.families = {}; });
  rejects([](MarkerObjectViewSpec& s) { s.families = {"apriltag_36h11", "apriltag_36h11"}; });
  rejects([](MarkerObjectViewSpec& s) { s.boxes_per_image = 0; });
  rejects([](MarkerObjectViewSpec& s) { s.min_margin_cells = 0; });
  rejects([](MarkerObjectViewSpec& s) { s.max_tag_tilt_deg = 89; });
  rejects([](MarkerObjectViewSpec& s) { s.min_side_px = 50, s.max_side_px = 40; });
  // Cannot fit: ten boxes with 200 px tags in 640x480.
  rejects([](MarkerObjectViewSpec& s) {
    s.boxes_per_image = 10;
    s.min_side_px = 200;
    s.max_side_px = 220;
  });
}

}  // namespace
}  // namespace waymark
