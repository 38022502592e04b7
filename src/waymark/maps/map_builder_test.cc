// Map building on rendered photos of 12 markers on two walls: positions against the truth in
// the anchor's frame, a marker moved between photos and one printed twice named and left out,
// and the bad inputs.

#include <waymark/maps/map_builder.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include <waymark/core/error.h>
#include <waymark/core/image_view.h>
#include <waymark/core/units.h>
#include <waymark/detect/marker_detector.h>
#include <waymark/markers/marker_geometry.h>
#include <waymark/markers/test_rng_test.h>
#include <waymark/sim/renderer.h>
#include <waymark/sim/target_print_from_spec.h>

namespace waymark {
namespace {

constexpr double kSideM = 0.12;
constexpr int kMarkers = 12;
constexpr int kViews = 30;
constexpr int kMovedId = 7;
constexpr int kMovedInViews = 10;                    // the first 10 photos show it moved
const Eigen::Vector3d kMovedByInMarker(0.03, 0, 0);  // 30 mm along its wall

const MarkerFamily& family() { return marker_family("apriltag_36h11"); }

Camera test_camera() {
  return Camera(1100, 1100, 639.5, 359.5, 1280, 720, Distortion{-0.05, 0.01, 0, 0, 0, 0, 0, 0});
}

// The walls meet at a vertical edge through the world origin (x right, y up, z out of wall A
// toward the camera), 110 degrees apart: wall A runs to -x, wall B turned 70 degrees toward the
// camera. Each holds 2 rows of 3 markers, 0.2 m apart; ids 0-5 on A, 6-11 on B.
Rigid3 world_from_marker(int id) {
  const double along_m = 0.15 + 0.2 * (id % 3);
  const double up_m = (id % 6) < 3 ? 0.1 : -0.1;
  if (id < 6) return Rigid3(Eigen::Quaterniond::Identity(), {-along_m, up_m, 0});
  const Eigen::Quaterniond wall_b(Eigen::AngleAxisd(-70 * M_PI / 180, Eigen::Vector3d::UnitY()));
  return Rigid3(wall_b, wall_b * Eigen::Vector3d(along_m, up_m, 0));
}

// A camera about 1 m from a point of the walls, looking at it from the room in front of them,
// rolled by up to 10 degrees.
Rigid3 random_camera_from_world(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(-1, 1);
  const Eigen::Vector3d look_at(0.25 * unit(rng) - 0.1, 0.1 * unit(rng), 0.15 + 0.1 * unit(rng));
  // Between the two walls' normals (0, 0, 1) and (-0.94, 0, 0.34), and up or down by 25 deg.
  const double azimuth_rad = (-35 + 40 * unit(rng)) * M_PI / 180;
  const double elevation_rad = 25 * unit(rng) * M_PI / 180;
  const Eigen::Vector3d from_target(std::sin(azimuth_rad) * std::cos(elevation_rad),
                                    std::sin(elevation_rad),
                                    std::cos(azimuth_rad) * std::cos(elevation_rad));
  const double distance_m = 1.0 + 0.2 * unit(rng);
  const Eigen::Vector3d eye = look_at + distance_m * from_target;
  const Eigen::Vector3d z = (look_at - eye).normalized();
  const Eigen::Vector3d x = Eigen::Vector3d(0, -1, 0).cross(z).normalized();
  const Eigen::Matrix3d world_from_camera_rotation =
      (Eigen::Matrix3d() << x, z.cross(x), z).finished() *
      Eigen::AngleAxisd(10 * unit(rng) * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Rigid3 world_from_camera(Eigen::Quaterniond(world_from_camera_rotation), eye);
  return world_from_camera.inverse();
}

// A second print of id kTwicePrintedId, on wall A above the others (0.3 m up, between the
// columns of ids 0 and 1), for the photos that show two prints of one id.
constexpr int kTwicePrintedId = 3;
const Rigid3 kSecondPrintInWorld(Eigen::Quaterniond::Identity(), {-0.25, 0.3, 0});

Scene wall_scene(const Rigid3& camera_from_world, bool moved, bool second_print = false) {
  Scene scene;
  scene.camera = test_camera();
  for (int id = 0; id < kMarkers; ++id) {
    Rigid3 world_from = world_from_marker(id);
    if (moved && id == kMovedId)
      world_from = world_from * Rigid3(Eigen::Quaterniond::Identity(), kMovedByInMarker);
    const std::string spec = "marker:apriltag_36h11:" + std::to_string(id) + ":120mm";
    scene.targets.push_back(
        {"tag" + std::to_string(id), target_print_from_spec(spec), camera_from_world * world_from});
  }
  if (second_print) {
    scene.targets.push_back({"second_print",
                             target_print_from_spec("marker:apriltag_36h11:" +
                                                    std::to_string(kTwicePrintedId) + ":120mm"),
                             camera_from_world * kSecondPrintInWorld});
  }
  scene.background.kind = Background::Kind::kTexture;
  scene.background.grey = 120;
  scene.blur.gaussian_sigma_px = 0.5;
  scene.noise_sigma_grey = 2.0;
  return scene;
}

struct Photos {
  std::vector<MapBuildView> still;       // every marker where it belongs
  std::vector<MapBuildView> with_moved;  // kMovedId moved in the first kMovedInViews
};

// Rendered once for every test: the photos with the marker moved differ only in the first
// kMovedInViews, so only those are rendered twice.
const Photos& photos() {
  static const Photos p = [] {
    std::mt19937_64 rng(14);
    const MarkerDetector detector;  // apriltag_36h11
    Photos out;
    for (int v = 0; v < kViews; ++v) {
      const Rigid3 camera_from_world = random_camera_from_world(rng);
      const std::uint64_t seed = rng();
      const std::string name = "view" + std::to_string(v);
      out.still.push_back({name, detector.detect(view_of(
                                     render(wall_scene(camera_from_world, false), seed).gray))});
      out.with_moved.push_back(
          v < kMovedInViews
              ? MapBuildView{name, detector.detect(view_of(
                                       render(wall_scene(camera_from_world, true), seed).gray))}
              : out.still.back());
    }
    return out;
  }();
  return p;
}

MapBuildOptions options_for_anchor(int anchor_id) {
  MapBuildOptions options;
  options.anchor_family = &family();
  options.anchor_id = anchor_id;
  options.side_m = [](const MarkerFamily&, int) { return kSideM; };
  return options;
}

const MarkerBuildReport* report_of(const MarkerMapBuild& build, int id) {
  for (const MarkerBuildReport& r : build.markers) {
    if (r.id == id) return &r;
  }
  return nullptr;
}

struct PositionErrors {
  double max_mm = 0;
  double mean_mm = 0;
  int markers = 0;
};

// Each mapped marker's centre against the truth, both in the anchor's frame.
PositionErrors position_errors(const MarkerMapBuild& build, int anchor_id) {
  const Rigid3 anchor_from_world = world_from_marker(anchor_id).inverse();
  PositionErrors e;
  for (const MapMarker& m : build.map.markers()) {
    const Eigen::Vector3d truth_m = (anchor_from_world * world_from_marker(m.id)).translation_m();
    const double error_mm = 1e3 * (m.map_from_marker.translation_m() - truth_m).norm();
    e.max_mm = std::max(e.max_mm, error_mm);
    e.mean_mm += error_mm;
    ++e.markers;
  }
  e.mean_mm /= std::max(e.markers, 1);
  return e;
}

TEST(MapBuilder, TwoWallsOfMarkersWithinAMillimetre) {
  const MarkerMapBuild build =
      build_marker_map(test_camera(), photos().still, options_for_anchor(0));
  ASSERT_EQ(build.map.markers().size(), std::size_t(kMarkers));
  EXPECT_EQ(build.map.markers().front().id, 0);
  const PositionErrors e = position_errors(build, 0);
  std::printf("12 markers, 30 views: position error max %.3f mm, mean %.3f mm; RMS %.3f px\n",
              e.max_mm, e.mean_mm, build.reprojection_rms_px);
  for (const MarkerBuildReport& r : build.markers) {
    std::printf("  id %2d: %2zu views, %.3f px, sigma %.3f mm, %zu caveats\n", r.id, r.views.size(),
                r.reprojection_rms_px, r.position_sigma_mm.maxCoeff(), r.caveats.size());
    EXPECT_EQ(r.outcome, MarkerOutcome::kMapped) << "id " << r.id;
    EXPECT_GE(r.views.size(), 2u) << "id " << r.id;
    EXPECT_LT(r.reprojection_rms_px, 0.5) << "id " << r.id;
  }
  EXPECT_LT(e.max_mm, 1.0);
  // The initialisation alone (no adjustment) reaches max 0.122 mm, mean 0.051 mm here: what the
  // adjustment adds must show.
  EXPECT_LT(e.max_mm, 0.09);
  for (const ViewBuildReport& v : build.views) EXPECT_TRUE(v.posed) << v.name;
}

TEST(MapBuilder, AnotherAnchorGivesTheSameMapInItsFrame) {
  const MarkerMapBuild build =
      build_marker_map(test_camera(), photos().still, options_for_anchor(9));
  ASSERT_EQ(build.map.markers().size(), std::size_t(kMarkers));
  EXPECT_EQ(build.map.markers().front().id, 9);
  EXPECT_LT(position_errors(build, 9).max_mm, 1.0);
}

TEST(MapBuilder, MarkerMovedBetweenPhotosIsNamedAndLeftOut) {
  const MarkerMapBuild build =
      build_marker_map(test_camera(), photos().with_moved, options_for_anchor(0));
  const MarkerBuildReport* moved = report_of(build, kMovedId);
  ASSERT_NE(moved, nullptr);
  EXPECT_EQ(moved->outcome, MarkerOutcome::kMoved);
  std::printf("moved marker %d: %zu of %zu views disagree, RMS %.2f px\n", kMovedId,
              moved->disagreeing_views.size(), moved->views.size(), moved->reprojection_rms_px);
  for (const auto& [view, rms_px] : moved->disagreeing_views) {
    std::printf("  %s: %.2f px\n", build.views[view].name.c_str(), rms_px);
    EXPECT_LT(view, std::size_t(kMovedInViews));  // only photos that show it moved disagree
  }
  EXPECT_FALSE(moved->disagreeing_views.empty());
  EXPECT_EQ(build.map.find(family(), kMovedId), nullptr);
  EXPECT_EQ(build.map.markers().size(), std::size_t(kMarkers - 1));
  for (const MarkerBuildReport& r : build.markers) {
    if (r.id != kMovedId) {
      EXPECT_EQ(r.outcome, MarkerOutcome::kMapped) << "id " << r.id;
    }
  }
  const PositionErrors e = position_errors(build, 0);
  std::printf("with marker %d moved: the other 11 within max %.3f mm, mean %.3f mm\n", kMovedId,
              e.max_mm, e.mean_mm);
  EXPECT_LT(e.max_mm, 1.0);
}

// Photos of the walls with a second print of id kTwicePrintedId: the first 12 views of photos().
const std::vector<MapBuildView>& photos_with_second_print() {
  static const std::vector<MapBuildView> views = [] {
    std::mt19937_64 rng(14);
    const MarkerDetector detector;
    std::vector<MapBuildView> out;
    for (int v = 0; v < 12; ++v) {
      const Rigid3 camera_from_world = random_camera_from_world(rng);
      const std::uint64_t seed = rng();
      out.push_back({"view" + std::to_string(v),
                     detector.detect(
                         view_of(render(wall_scene(camera_from_world, false, true), seed).gray))});
    }
    return out;
  }();
  return views;
}

// Two prints of one id in the same photos: the detector reports both (it keeps every place),
// and the builder must neither average them into one marker nor call it moved, but name it as
// printed twice, with the photos that show both, and leave it out.
TEST(MapBuilder, TwoPrintsOfOneIdAreNamedAndLeftOut) {
  const std::vector<MapBuildView>& views = photos_with_second_print();
  std::size_t views_with_both = 0;
  for (const MapBuildView& v : views) {
    views_with_both += std::count_if(v.markers.begin(), v.markers.end(),
                                     [](const auto& d) { return d.id == kTwicePrintedId; }) == 2;
  }
  ASSERT_GE(views_with_both, 2u) << "the scene should show both prints in several photos";
  const MarkerMapBuild build = build_marker_map(test_camera(), views, options_for_anchor(0));
  const MarkerBuildReport* twice = report_of(build, kTwicePrintedId);
  ASSERT_NE(twice, nullptr);
  EXPECT_EQ(twice->outcome, MarkerOutcome::kTwoPrints);
  EXPECT_EQ(twice->views_seen_twice.size(), views_with_both);
  for (std::size_t v : twice->views_seen_twice) {
    EXPECT_EQ(std::count_if(views[v].markers.begin(), views[v].markers.end(),
                            [](const auto& d) { return d.id == kTwicePrintedId; }),
              2)
        << views[v].name;
  }
  EXPECT_EQ(build.map.find(family(), kTwicePrintedId), nullptr);
  for (const MarkerBuildReport& r : build.markers) {
    if (r.id != kTwicePrintedId) {
      EXPECT_EQ(r.outcome, MarkerOutcome::kMapped) << "id " << r.id;
    }
  }
  const PositionErrors e = position_errors(build, 0);
  std::printf(
      "two prints of id %d seen together in %zu of %zu photos: left out; the other %d "
      "within max %.3f mm\n",
      kTwicePrintedId, views_with_both, views.size(), e.markers, e.max_mm);
  EXPECT_EQ(e.markers, kMarkers - 1);
  EXPECT_LT(e.max_mm, 1.0);
}

TEST(MapBuilder, AnAnchorPrintedTwiceIsRefused) {
  try {
    build_marker_map(test_camera(), photos_with_second_print(),
                     options_for_anchor(kTwicePrintedId));
    FAIL() << "no error";
  } catch (const InvalidArgument& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("the anchor, apriltag_36h11 id 3, is printed twice"), std::string::npos)
        << message;
    EXPECT_NE(message.find("choose another anchor"), std::string::npos) << message;
  }
}

// Detections by projecting the true corners: for the checks that need no image.
MapBuildView projected_view(const Rigid3& camera_from_world, const std::vector<int>& ids) {
  MapBuildView view{"projected", {}};
  for (int id : ids) {
    MarkerDetection d{&family(), id, {}, 0, 0};
    const auto corners = marker_corners_in_marker(kSideM);
    for (int c = 0; c < 4; ++c) {
      d.corners_px[c] =
          *test_camera().project(camera_from_world * world_from_marker(id) * corners[c]);
    }
    view.markers.push_back(d);
  }
  return view;
}

TEST(MapBuilder, MarkerLinkedToTheAnchorByNoViewIsReported) {
  std::mt19937_64 rng = testing::test_rng();
  const Rigid3 a = random_camera_from_world(rng);
  const Rigid3 b = random_camera_from_world(rng);
  const std::vector<MapBuildView> views = {projected_view(a, {0, 1, 2}), projected_view(b, {1, 2}),
                                           projected_view(b, {4})};
  const MarkerMapBuild build = build_marker_map(test_camera(), views, options_for_anchor(0));
  EXPECT_EQ(build.map.markers().size(), 3u);
  const MarkerBuildReport* lone = report_of(build, 4);
  ASSERT_NE(lone, nullptr);
  EXPECT_EQ(lone->outcome, MarkerOutcome::kUnconnected);
  EXPECT_FALSE(build.views[2].posed);
  EXPECT_TRUE(build.views[1].posed);
  // Marker 0 is seen once: flagged.
  const MarkerBuildReport* anchor = report_of(build, 0);
  ASSERT_NE(anchor, nullptr);
  EXPECT_NE(std::find(anchor->caveats.begin(), anchor->caveats.end(), MarkerCaveat::kFewViews),
            anchor->caveats.end());
}

std::string build_error(const std::vector<MapBuildView>& views, int anchor_id) {
  try {
    build_marker_map(test_camera(), views, options_for_anchor(anchor_id));
  } catch (const InvalidArgument& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(MapBuilder, BadInputsAreNamed) {
  std::mt19937_64 rng = testing::test_rng();
  const MapBuildView view = projected_view(random_camera_from_world(rng), {0, 1, 2});
  EXPECT_NE(build_error({view}, 0).find("at least 2 images"), std::string::npos);
  EXPECT_NE(build_error({view, view}, 5).find("apriltag_36h11 id 5, is in none of the 2 images"),
            std::string::npos);
  EXPECT_NE(build_error({{"a", {}}, {"b", {}}}, 0).find("no markers were found"),
            std::string::npos);
  MapBuildOptions options = options_for_anchor(0);
  options.side_m = [](const MarkerFamily&, int) { return -1.0; };
  EXPECT_THROW(build_marker_map(test_camera(), {view, view}, options), InvalidArgument);
  options = options_for_anchor(0);
  options.moved_rms_px = 0;
  EXPECT_THROW(build_marker_map(test_camera(), {view, view}, options), InvalidArgument);
}

}  // namespace
}  // namespace waymark
