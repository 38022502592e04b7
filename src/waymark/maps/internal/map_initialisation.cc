#include <waymark/maps/internal/map_initialisation.h>

#include <algorithm>
#include <limits>
#include <vector>

#include <waymark/core/statistics.h>

namespace waymark::internal {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

bool usable(const BuildMarker& m) { return m.placed && !m.left_out; }

// The placed markers the view sees as a map, with its detections of them, for solve_map_pose.
bool pose_view(BuildProblem& problem, std::size_t view, const MapPoseOptions& options) {
  MarkerMap placed;
  std::vector<MarkerDetection> detections;
  for (const BuildObservation& o : problem.observations) {
    const BuildMarker& m = problem.markers[o.marker];
    if (o.view != view || !usable(m)) continue;
    placed.add({m.family, m.id, m.side_m, m.map_from_marker, {}});
    detections.push_back({m.family, m.id, o.corners_px, 0, 0});
  }
  if (detections.empty()) return false;
  const std::optional<MapPose> pose = solve_map_pose(problem.camera, placed, detections, options);
  if (!pose) return false;
  problem.views[view].posed = true;
  problem.views[view].camera_from_map = pose->camera_from_map;
  return true;
}

struct ViewChoice {
  std::size_t placed_seen = 0;
  double clearest_ratio = kInfinity;  // the lowest ambiguity ratio of its placed markers
};

// The unposed view to pose next (see the header); nullopt when no untried one sees a placed
// marker. `tried_at` holds, per view, how many placed markers it saw when its pose failed.
std::optional<std::size_t> next_view(const BuildProblem& problem,
                                     const std::vector<std::size_t>& tried_at) {
  std::vector<ViewChoice> choices(problem.views.size());
  for (const BuildObservation& o : problem.observations) {
    if (!usable(problem.markers[o.marker]) || problem.views[o.view].posed) continue;
    ViewChoice& c = choices[o.view];
    ++c.placed_seen;
    if (o.own_pose) c.clearest_ratio = std::min(c.clearest_ratio, o.own_pose->ambiguity_ratio);
  }
  std::optional<std::size_t> best;
  for (std::size_t v = 0; v < choices.size(); ++v) {
    const ViewChoice& c = choices[v];
    if (c.placed_seen == 0 || c.placed_seen <= tried_at[v]) continue;
    if (!best || c.placed_seen > choices[*best].placed_seen ||
        (c.placed_seen == choices[*best].placed_seen &&
         c.clearest_ratio < choices[*best].clearest_ratio)) {
      best = v;
    }
  }
  return best;
}

// The median RMS of the marker's corners at `map_from_marker` over the posed views that see it.
double median_fit_px(BuildProblem& problem, std::size_t marker, const Rigid3& map_from_marker) {
  BuildMarker& m = problem.markers[marker];
  const Rigid3 kept = m.map_from_marker;
  m.map_from_marker = map_from_marker;
  std::vector<double> rms_px;
  for (const BuildObservation& o : problem.observations) {
    if (o.marker == marker && problem.views[o.view].posed) {
      rms_px.push_back(problem.observation_rms_px(o));
    }
  }
  m.map_from_marker = kept;
  return median(rms_px);
}

void place_marker(BuildProblem& problem, std::size_t marker) {
  double best_px = kInfinity;
  Rigid3 best;
  for (const BuildObservation& o : problem.observations) {
    if (o.marker != marker || !problem.views[o.view].posed || !o.own_pose) continue;
    const Rigid3 map_from_camera = problem.views[o.view].camera_from_map.inverse();
    for (const MarkerPoseSolution* s : {&o.own_pose->best, &o.own_pose->alternative}) {
      const Rigid3 candidate = map_from_camera * s->camera_from_marker;
      const double fit_px = median_fit_px(problem, marker, candidate);
      if (fit_px < best_px) {
        best_px = fit_px;
        best = candidate;
      }
    }
  }
  if (best_px == kInfinity) return;
  problem.markers[marker].placed = true;
  problem.markers[marker].map_from_marker = best;
}

void place_seen_markers(BuildProblem& problem) {
  for (std::size_t i = 0; i < problem.markers.size(); ++i) {
    if (i != problem.anchor && !problem.markers[i].left_out) place_marker(problem, i);
  }
}

}  // namespace

void initialise_map(BuildProblem& problem, const MapPoseOptions& view_pose) {
  for (BuildMarker& m : problem.markers) m.placed = false;
  for (BuildView& v : problem.views) v.posed = false;
  BuildMarker& anchor = problem.markers[problem.anchor];
  anchor.placed = !anchor.left_out;
  anchor.map_from_marker = Rigid3();
  std::vector<std::size_t> tried_at(problem.views.size(), 0);
  while (const std::optional<std::size_t> view = next_view(problem, tried_at)) {
    if (!pose_view(problem, *view, view_pose)) {
      tried_at[*view] = 0;
      for (const BuildObservation& o : problem.observations) {
        tried_at[*view] += o.view == *view && usable(problem.markers[o.marker]);
      }
      continue;
    }
    place_seen_markers(problem);
  }
  for (std::size_t v = 0; v < problem.views.size(); ++v) {
    if (problem.views[v].posed) pose_view(problem, v, view_pose);
  }
}

}  // namespace waymark::internal
