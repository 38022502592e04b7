#include <waymark/sim/marker_views.h>

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <waymark/core/camera.h>
#include <waymark/core/error.h>
#include <waymark/markers/marker_geometry.h>
#include <waymark/sim/printed_square_test.h>

namespace waymark {
namespace {

using test::Quad;
using test::square_point;

MarkerViewSpec clean_spec() {
  MarkerViewSpec spec;
  spec.width_px = 320;
  spec.height_px = 240;
  spec.background = MarkerViewSpec::BackgroundKind::kUniform;
  return spec;
}

// An image polygon on a mask `scale` times finer whose origin is image point `origin`.
std::vector<cv::Point> mask_polygon(const std::vector<Eigen::Vector2d>& polygon_px,
                                    const Eigen::Vector2d& origin, double scale) {
  std::vector<cv::Point> out;
  for (const Eigen::Vector2d& p : polygon_px) {
    out.emplace_back(static_cast<int>(std::lround((p.x() - origin.x()) * scale)),
                     static_cast<int>(std::lround((p.y() - origin.y()) * scale)));
  }
  return out;
}

// The square [lo, hi]^2 of the printed square (units of its side), as an image polygon.
std::vector<Eigen::Vector2d> sub_square(const Quad& corners, double lo, double hi) {
  std::vector<Eigen::Vector2d> polygon;
  for (const auto& [s, t] : {std::pair{lo, lo}, {hi, lo}, {hi, hi}, {lo, hi}}) {
    polygon.push_back(square_point(corners, s, t));
  }
  return polygon;
}

// Separating-axis test for two convex polygons.
bool convex_overlap(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
  for (const auto* poly : {&a, &b}) {
    for (std::size_t i = 0; i < poly->size(); ++i) {
      const Eigen::Vector2d edge = (*poly)[(i + 1) % poly->size()] - (*poly)[i];
      const Eigen::Vector2d axis(-edge.y(), edge.x());
      double a_lo = 1e300, a_hi = -1e300, b_lo = 1e300, b_hi = -1e300;
      for (const Eigen::Vector2d& p : a) {
        a_lo = std::min(a_lo, axis.dot(p));
        a_hi = std::max(a_hi, axis.dot(p));
      }
      for (const Eigen::Vector2d& p : b) {
        b_lo = std::min(b_lo, axis.dot(p));
        b_hi = std::max(b_hi, axis.dot(p));
      }
      if (a_hi < b_lo || b_hi < a_lo) return false;
    }
  }
  return true;
}

TEST(MarkerViews, SameSeedGivesTheSameViewAndOtherSeedsDiffer) {
  MarkerViewSpec spec = clean_spec();
  spec.families = {"apriltag_36h11", "aruco_6x6_250"};
  spec.markers_per_image = 4;
  spec.conditions = MarkerViewSpec::Conditions::kVaried;
  spec.background = MarkerViewSpec::BackgroundKind::kTexture;
  const MarkerView a = random_marker_view(spec, 41);
  const MarkerView b = random_marker_view(spec, 41);
  const MarkerView c = random_marker_view(spec, 42);
  EXPECT_EQ(cv::countNonZero(a.rendered.gray != b.rendered.gray), 0);
  EXPECT_GT(cv::countNonZero(a.rendered.gray != c.rendered.gray), 0);
  ASSERT_EQ(a.markers.size(), 4u);
  for (std::size_t i = 0; i < a.markers.size(); ++i) {
    EXPECT_EQ(a.markers[i].id, b.markers[i].id);
    EXPECT_EQ(a.markers[i].corners_px[2], b.markers[i].corners_px[2]);
    // Families alternate, so both appear.
    EXPECT_EQ(a.markers[i].family->name(), spec.families[i % 2]);
  }
}

TEST(MarkerViews, TruthCornersAreTheProjectionOfThePrintedSquare) {
  MarkerViewSpec spec = clean_spec();
  spec.markers_per_image = 3;
  spec.min_side_px = 40;
  spec.max_side_px = 70;
  spec.min_tilt_deg = 20;
  spec.max_tilt_deg = 50;
  const MarkerView view = random_marker_view(spec, 7);
  const Camera camera = Camera::from_horizontal_fov_deg(70, 320, 240);
  ASSERT_EQ(view.markers.size(), 3u);
  for (std::size_t i = 0; i < view.markers.size(); ++i) {
    const MarkerTruth& m = view.markers[i];
    const Rigid3& pose = view.rendered.truth[i].camera_from_target;
    const std::array<Eigen::Vector3d, 4> corners = marker_corners_in_marker(spec.marker_side_m);
    double longest = 0;
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector2d expected = *camera.project(pose * corners[k]);
      EXPECT_LT((m.corners_px[k] - expected).norm(), 1e-9);
      longest = std::max(longest, (m.corners_px[(k + 1) % 4] - m.corners_px[k]).norm());
    }
    EXPECT_NEAR(m.side_px, longest, 1e-9);
    EXPECT_GE(m.side_px, spec.min_side_px);
    EXPECT_LE(m.side_px, spec.max_side_px);
    EXPECT_GE(m.tilt_deg, spec.min_tilt_deg - 1e-6);
    EXPECT_LE(m.tilt_deg, spec.max_tilt_deg + 1e-6);
    // The image agrees: black in the middle of the top-left border cell (apriltag_36h11 has 8
    // cells), white in the middle of the quiet zone beside it.
    const auto grey_at = [&](double s, double t) {
      const Eigen::Vector2d p = square_point(m.corners_px, s, t);
      return view.rendered.gray.at<std::uint8_t>(static_cast<int>(std::lround(p.y())),
                                                 static_cast<int>(std::lround(p.x())));
    };
    EXPECT_LT(grey_at(0.5 / 8, 0.5 / 8), 40);
    EXPECT_GT(grey_at(-0.5 / 8, 0.5 / 8), 215);
  }
}

TEST(MarkerViews, MarkersAndTheirQuietZonesDoNotOverlap) {
  MarkerViewSpec spec = clean_spec();
  spec.width_px = 640;
  spec.height_px = 480;
  spec.markers_per_image = 24;
  spec.min_side_px = 20;
  spec.max_side_px = 50;
  spec.max_tilt_deg = 60;
  for (std::uint64_t seed = 100; seed < 102; ++seed) {
    const MarkerView view = random_marker_view(spec, seed);
    ASSERT_EQ(view.markers.size(), 24u);
    std::vector<std::vector<Eigen::Vector2d>> zones;
    for (const MarkerTruth& m : view.markers) {
      // One cell of quiet zone (apriltag_36h11: 8 cells) around the printed square.
      std::vector<Eigen::Vector2d> zone;
      for (const auto& [s, t] :
           {std::pair{-0.125, -0.125}, {1.125, -0.125}, {1.125, 1.125}, {-0.125, 1.125}}) {
        zone.push_back(square_point(m.corners_px, s, t));
      }
      zones.push_back(zone);
    }
    for (std::size_t i = 0; i < zones.size(); ++i) {
      for (std::size_t j = i + 1; j < zones.size(); ++j) {
        EXPECT_FALSE(convex_overlap(zones[i], zones[j]))
            << "seed " << seed << ": " << i << ", " << j;
      }
    }
  }
}

TEST(MarkerViews, OccluderCoversTheAskedFractionOfTheBorder) {
  for (const double fraction : {0.05, 0.1}) {
    MarkerViewSpec spec = clean_spec();
    spec.width_px = 640;
    spec.height_px = 480;
    spec.markers_per_image = 2;
    spec.min_side_px = 80;
    spec.max_side_px = 100;
    spec.max_tilt_deg = 50;
    spec.stressors.occluded_border_fraction = fraction;
    for (std::uint64_t seed = 1; seed <= 2; ++seed) {
      const MarkerView view = random_marker_view(spec, seed);
      for (const MarkerTruth& m : view.markers) {
        EXPECT_NEAR(m.occluded_border_fraction, fraction, 1e-6);
        ASSERT_GE(m.occluder_px.size(), 4u);
        // Rendered masks at 8x: the black ring (printed square minus the square one cell in,
        // apriltag_36h11: 8 cells) and the occluder; the fraction is their overlap over the ring.
        constexpr double kScale = 8;
        const std::vector<Eigen::Vector2d> zone = sub_square(m.corners_px, -0.2, 1.2);
        Eigen::Vector2d origin = zone.front(), far = zone.front();
        for (const Eigen::Vector2d& p : zone) {
          origin = origin.cwiseMin(p);
          far = far.cwiseMax(p);
        }
        const cv::Size size(static_cast<int>((far.x() - origin.x()) * kScale) + 1,
                            static_cast<int>((far.y() - origin.y()) * kScale) + 1);
        const auto mask = [&](const std::vector<Eigen::Vector2d>& polygon_px) {
          cv::Mat out(size, CV_8UC1, cv::Scalar(0));
          cv::fillPoly(out, std::vector{mask_polygon(polygon_px, origin, kScale)}, 255);
          return out;
        };
        const cv::Mat ring =
            mask(sub_square(m.corners_px, 0, 1)) & ~mask(sub_square(m.corners_px, 0.125, 0.875));
        const cv::Mat occluder = mask(m.occluder_px);
        const double measured =
            static_cast<double>(cv::countNonZero(ring & occluder)) / cv::countNonZero(ring);
        EXPECT_NEAR(measured, fraction, 0.01) << "seed " << seed;
        // It never reaches the data cells: none of the square one cell in is covered.
        EXPECT_EQ(cv::countNonZero(mask(sub_square(m.corners_px, 0.135, 0.865)) & occluder), 0);
      }
    }
  }
}

TEST(MarkerViews, BorderRingFollowsTheFamilyLayout) {
  const Quad corners = {Eigen::Vector2d(10.3, 20.1), {93.7, 25.2}, {88.4, 101.9}, {12.2, 97.5}};
  // apriltag_36h11: 8 cells, the ring from the printed square to one cell in.
  auto ring = marker_border_ring_px(marker_family("apriltag_36h11"), corners);
  for (int k = 0; k < 4; ++k) EXPECT_LT((ring[0][k] - corners[k]).norm(), 1e-9);
  EXPECT_LT((ring[1][0] - square_point(corners, 1.0 / 8, 1.0 / 8)).norm(), 1e-3);
  EXPECT_LT((ring[1][2] - square_point(corners, 7.0 / 8, 7.0 / 8)).norm(), 1e-3);
  // apriltag_41h12: 9 cells, the black ring is the second ring: from one cell in to two.
  ring = marker_border_ring_px(marker_family("apriltag_41h12"), corners);
  EXPECT_LT((ring[0][1] - square_point(corners, 8.0 / 9, 1.0 / 9)).norm(), 1e-3);
  EXPECT_LT((ring[1][3] - square_point(corners, 2.0 / 9, 7.0 / 9)).norm(), 1e-3);
}

TEST(MarkerViews, ShadowEdgeDarkensPartOfEachQuietZone) {
  MarkerViewSpec spec = clean_spec();
  spec.stressors.shadow_edge = true;
  spec.markers_per_image = 2;
  spec.min_side_px = 50;
  spec.max_side_px = 60;
  const MarkerView view = random_marker_view(spec, 5);
  for (const MarkerTruth& m : view.markers) {
    // Around the quiet zone's middle (half a cell outside the printed square): white paper,
    // lit in part and in the shadow (at most 70 % of the light) in part.
    int lit = 0, shaded = 0;
    for (int i = 0; i < 64; ++i) {
      const double u = (i % 16 + 0.5) / 16 * 1.125 - 0.0625;
      const double s = std::array{u, 1.0625, 1.0 - u, -0.0625}[i / 16];
      const double t = std::array{-0.0625, u, 1.0625, 1.0 - u}[i / 16];
      const Eigen::Vector2d p = square_point(m.corners_px, s, t);
      const int grey = view.rendered.gray.at<std::uint8_t>(static_cast<int>(std::lround(p.y())),
                                                           static_cast<int>(std::lround(p.x())));
      lit += grey > 245 ? 1 : 0;
      shaded += grey < 185 ? 1 : 0;
    }
    EXPECT_GT(lit, 0);
    EXPECT_GT(shaded, 0);
  }
  const cv::Mat empty = random_empty_marker_view(spec, 5);
  EXPECT_EQ(empty.size(), cv::Size(320, 240));
  EXPECT_EQ(empty.type(), CV_8UC1);
}

TEST(MarkerViews, FamilyIdsDrawThatFamilyFromItsOwnIds) {
  MarkerViewSpec spec = clean_spec();
  spec.width_px = 640;
  spec.height_px = 480;
  spec.families = {"apriltag_36h11", "aruco_6x6_250"};
  spec.family_ids = {{"aruco_6x6_250", {28, 46, 157}}};
  spec.markers_per_image = 6;
  const std::vector<int> pool = spec.family_ids.at("aruco_6x6_250");
  bool other_ids = false;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const MarkerView view = random_marker_view(spec, seed);
    ASSERT_EQ(view.markers.size(), 6u);
    for (const MarkerTruth& m : view.markers) {
      if (m.family->name() == "aruco_6x6_250") {
        EXPECT_NE(std::find(pool.begin(), pool.end(), m.id), pool.end()) << m.id;
      } else {
        other_ids |= std::find(pool.begin(), pool.end(), m.id) == pool.end();
      }
    }
  }
  // The other family still draws from all its ids.
  EXPECT_TRUE(other_ids);
}

TEST(MarkerViews, PhotoOfTheImageSizeIsUsedPixelForPixel) {
  MarkerViewSpec spec = clean_spec();
  cv::Mat photo(spec.height_px, spec.width_px, CV_8UC1);
  cv::randu(photo, 0, 256);
  spec.background = MarkerViewSpec::BackgroundKind::kPhoto;
  spec.background_photos = {photo};
  EXPECT_EQ(cv::countNonZero(random_empty_marker_view(spec, 3) != photo), 0);
  // With markers, every pixel away from their quiet zones is the photo's.
  spec.markers_per_image = 2;
  const MarkerView view = random_marker_view(spec, 3);
  cv::Mat away(photo.size(), CV_8UC1, cv::Scalar(255));
  for (const MarkerTruth& m : view.markers) {
    std::vector<cv::Point> zone;
    for (const Eigen::Vector2d& p : sub_square(m.corners_px, -0.2, 1.2)) {
      zone.emplace_back(static_cast<int>(std::lround(p.x())), static_cast<int>(std::lround(p.y())));
    }
    cv::fillConvexPoly(away, zone, 0);
  }
  EXPECT_GT(cv::countNonZero(away), photo.total() / 2);
  EXPECT_EQ(cv::countNonZero((view.rendered.gray != photo) & away), 0);
}

TEST(MarkerViews, BadSpecsAreRejected) {
  const auto rejects = [](auto change) {
    MarkerViewSpec spec = clean_spec();
    change(spec);
    EXPECT_THROW(random_marker_view(spec, 1), InvalidArgument);
  };
  rejects([](MarkerViewSpec& s) { s.families = {"apriltag_99h1"}; });
  rejects([](MarkerViewSpec& s) { s.families = {}; });
  rejects([](MarkerViewSpec& s) { s.families = {"aruco_4x4_50", "aruco_4x4_50"}; });
  rejects([](MarkerViewSpec& s) { s.ids = {587}; });
  rejects([](MarkerViewSpec& s) {
    s.ids = {1, 2};
    s.markers_per_image = 3;
  });
  rejects([](MarkerViewSpec& s) { s.family_ids = {{"aruco_6x6_250", {1}}}; });  // not drawn
  rejects([](MarkerViewSpec& s) {
    s.family_ids = {{"apriltag_36h11", {1}}};
    s.markers_per_image = 2;
  });
  rejects([](MarkerViewSpec& s) { s.family_ids = {{"apriltag_36h11", {1, 1}}}; });
  rejects([](MarkerViewSpec& s) { s.min_side_px = 50, s.max_side_px = 40; });
  rejects([](MarkerViewSpec& s) { s.max_tilt_deg = 90; });
  rejects([](MarkerViewSpec& s) { s.background = MarkerViewSpec::BackgroundKind::kPhoto; });
  rejects([](MarkerViewSpec& s) { s.stressors.occluded_border_fraction = 0.5; });
  rejects([](MarkerViewSpec& s) { s.stressors.noise_sigma_grey = -1; });
  // Cannot fit: 30 markers of 150 px in 320x240.
  rejects([](MarkerViewSpec& s) {
    s.markers_per_image = 30;
    s.min_side_px = 150;
    s.max_side_px = 160;
  });
}

}  // namespace
}  // namespace waymark
