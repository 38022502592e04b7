// The initialisation places a marker at the solution of its planar ambiguity that the other
// views agree with, not at whichever its own pose in one view ranked first.

#include <waymark/maps/internal/map_initialisation.h>

#include <gtest/gtest.h>

#include <waymark/markers/marker_geometry.h>

namespace waymark::internal {
namespace {

constexpr double kSideM = 0.1;

Camera test_camera() { return Camera(900, 900, 639.5, 359.5, 1280, 720); }

// Four markers on a plane tilted about y, 0.2 m apart.
Rigid3 map_from_marker(int id) {
  const Eigen::Quaterniond tilt(Eigen::AngleAxisd(0.3 * id, Eigen::Vector3d::UnitY()));
  return Rigid3(tilt, {0.2 * (id % 2), 0.2 * (id / 2), 0});
}

// Cameras 1 m in front, from the left, the middle and the right.
Rigid3 camera_from_map(int view) {
  const Rigid3 map_from_camera(
      Eigen::Quaterniond(Eigen::AngleAxisd(M_PI + 0.3 * (view - 1), Eigen::Vector3d::UnitY())),
      {0.1 + 0.4 * (view - 1), 0.1, 1.0});
  return map_from_camera.inverse();
}

BuildProblem projected_problem() {
  BuildProblem problem;
  problem.camera = test_camera();
  for (int id = 0; id < 4; ++id) {
    BuildMarker m;
    m.family = &marker_family("apriltag_36h11");
    m.id = id;
    m.side_m = kSideM;
    m.corners_in_marker = marker_corners_in_marker(kSideM);
    problem.markers.push_back(m);
  }
  problem.views.resize(3);
  for (int v = 0; v < 3; ++v) {
    for (int id = 0; id < 4; ++id) {
      BuildObservation o{std::size_t(v), std::size_t(id), {}, std::nullopt};
      for (int c = 0; c < 4; ++c) {
        o.corners_px[c] = *problem.camera.project(camera_from_map(v) * map_from_marker(id) *
                                                  problem.markers[id].corners_in_marker[c]);
      }
      o.own_pose = solve_marker_pose(problem.camera, o.corners_px, kSideM);
      problem.observations.push_back(o);
    }
  }
  return problem;
}

TEST(MapInitialisation, FlippedOwnPoseIsNotTakenBlindly) {
  BuildProblem problem = projected_problem();
  // Marker 2's own poses rank the wrong solution of the ambiguity first in every view, as noise
  // does for a small, far, frontal marker.
  for (BuildObservation& o : problem.observations) {
    if (o.marker == 2) std::swap(o.own_pose->best, o.own_pose->alternative);
  }
  initialise_map(problem, {});
  for (int id = 0; id < 4; ++id) {
    ASSERT_TRUE(problem.markers[id].placed) << id;
    const Rigid3& placed = problem.markers[id].map_from_marker;
    EXPECT_LT((placed.translation_m() - map_from_marker(id).translation_m()).norm(), 1e-4) << id;
    EXPECT_LT(rotation_angle_between_rad(placed, map_from_marker(id)), 1e-3) << id;
  }
  for (const BuildView& v : problem.views) EXPECT_TRUE(v.posed);
}

}  // namespace
}  // namespace waymark::internal
