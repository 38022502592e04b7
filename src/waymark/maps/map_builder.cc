#include <waymark/maps/map_builder.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <utility>

#include <waymark/core/error.h>
#include <waymark/maps/internal/map_build_problem.h>
#include <waymark/maps/internal/map_bundle_adjustment.h>
#include <waymark/maps/internal/map_initialisation.h>
#include <waymark/markers/marker_geometry.h>

namespace waymark {
namespace {

using internal::BuildMarker;
using internal::BuildObservation;
using internal::BuildProblem;

constexpr int kPoseDof = 6;

std::string marker_name(const MarkerFamily& family, int id) {
  return std::string(family.name()) + " id " + std::to_string(id);
}

double checked_side_m(const MapBuildOptions& options, const MarkerFamily& family, int id) {
  const double side_m = options.side_m(family, id);
  if (!(side_m > 0) || !std::isfinite(side_m)) {
    throw InvalidArgument("the side of " + marker_name(family, id) +
                          " must be a positive length (got " + std::to_string(side_m) + " m)");
  }
  return side_m;
}

// Step 1, two prints: a marker with more than one observation in view `view` (its latest) is
// printed twice; it is left out.
void leave_out_markers_seen_twice(BuildProblem& problem, std::size_t view) {
  std::map<std::size_t, int> count;
  for (auto o = problem.observations.rbegin(); o != problem.observations.rend() && o->view == view;
       ++o)
    ++count[o->marker];
  for (const auto& [marker, observations] : count) {
    if (observations < 2) continue;
    problem.markers[marker].left_out = true;
    problem.markers[marker].views_seen_twice.push_back(view);
  }
}

// Step 1: every detection as an observation of its marker, with its own pose.
BuildProblem collect(const Camera& camera, const std::vector<MapBuildView>& views,
                     const MapBuildOptions& options) {
  BuildProblem problem;
  problem.camera = camera;
  problem.views.resize(views.size());
  std::map<std::pair<const MarkerFamily*, int>, std::size_t> index;
  for (std::size_t v = 0; v < views.size(); ++v) {
    for (const MarkerDetection& d : views[v].markers) {
      const auto [it, is_new] = index.try_emplace({d.family, d.id}, problem.markers.size());
      if (is_new) {
        BuildMarker m;
        m.family = d.family;
        m.id = d.id;
        m.side_m = checked_side_m(options, *d.family, d.id);
        m.corners_in_marker = marker_corners_in_marker(m.side_m);
        problem.markers.push_back(m);
      }
      BuildObservation o{v, it->second, d.corners_px, std::nullopt};
      try {
        o.own_pose = solve_marker_pose(camera, d.corners_px, problem.markers[it->second].side_m,
                                       options.view_pose.marker);
      } catch (const InvalidArgument&) {
        // Degenerate corners: no candidate pose, but the adjustment still uses them.
      }
      problem.observations.push_back(std::move(o));
    }
    leave_out_markers_seen_twice(problem, v);
  }
  return problem;
}

std::size_t find_anchor(const BuildProblem& problem, const MapBuildOptions& options,
                        std::size_t view_count) {
  std::string seen;
  for (std::size_t i = 0; i < problem.markers.size(); ++i) {
    const BuildMarker& m = problem.markers[i];
    if (m.family == options.anchor_family && m.id == options.anchor_id) return i;
    if (!seen.empty()) seen += ", ";
    seen += marker_name(*m.family, m.id);
  }
  throw InvalidArgument("the anchor, " + marker_name(*options.anchor_family, options.anchor_id) +
                        ", is in none of the " + std::to_string(view_count) +
                        " images; choose one of the markers seen: " + seen);
}

struct MovedMarker {
  std::size_t marker = 0;
  double rms_px = 0;
  std::vector<std::pair<std::size_t, double>> disagreeing_views;
};

// Step 4: of the markers with a view whose corners miss by more than moved_rms_px, the one
// that misses most.
std::optional<MovedMarker> worst_moved_marker(const BuildProblem& problem, double moved_rms_px) {
  std::optional<MovedMarker> worst;
  double worst_px = 0;
  for (std::size_t i = 0; i < problem.markers.size(); ++i) {
    MovedMarker candidate{i, 0, {}};
    double max_px = 0, sum_sq_px2 = 0;
    int used = 0;
    for (const BuildObservation& o : problem.observations) {
      if (o.marker != i || !problem.in_use(o)) continue;
      const double rms_px = problem.observation_rms_px(o);
      max_px = std::max(max_px, rms_px);
      sum_sq_px2 += rms_px * rms_px;
      ++used;
      if (rms_px > moved_rms_px) candidate.disagreeing_views.emplace_back(o.view, rms_px);
    }
    if (candidate.disagreeing_views.empty() || max_px <= worst_px) continue;
    worst_px = max_px;
    candidate.rms_px = std::sqrt(sum_sq_px2 / used);
    worst = std::move(candidate);
  }
  return worst;
}

struct Fit {
  double sum_sq_px2 = 0;
  std::size_t corners = 0;
  double rms_px() const { return corners == 0 ? 0 : std::sqrt(sum_sq_px2 / double(corners)); }
};

void add(Fit& fit, double observation_rms_px) {
  fit.sum_sq_px2 += 4 * observation_rms_px * observation_rms_px;
  fit.corners += 4;
}

// The covariance's corner sigma: the floor, or the residuals' own estimate when larger.
double corner_sigma_px(const BuildProblem& problem, const Fit& total, double floor_px) {
  std::size_t blocks = 0;
  for (const auto& v : problem.views) blocks += v.posed;
  for (const BuildMarker& m : problem.markers) blocks += m.placed && !m.left_out;
  const double dof = 2.0 * double(total.corners) - kPoseDof * (double(blocks) - 1);
  if (dof <= 0) return floor_px;
  return std::max(floor_px, std::sqrt(total.sum_sq_px2 / dof));
}

MarkerBuildReport mapped_report(const BuildProblem& problem, std::size_t i,
                                const internal::MapAdjustment& adjustment, double sigma_px,
                                const MapBuildOptions& options) {
  const BuildMarker& m = problem.markers[i];
  MarkerBuildReport report{m.family, m.id, MarkerOutcome::kMapped, {}, 0, {}, {}, {}, {}};
  Fit fit;
  bool only_ambiguous = true;
  for (const BuildObservation& o : problem.observations) {
    if (o.marker != i || !problem.in_use(o)) continue;
    report.views.push_back(o.view);
    add(fit, problem.observation_rms_px(o));
    only_ambiguous &= !o.own_pose || o.own_pose->ambiguous;
  }
  report.reprojection_rms_px = fit.rms_px();
  if (report.views.size() < 2) report.caveats.push_back(MarkerCaveat::kFewViews);
  if (i != problem.anchor) {
    if (adjustment.position_covariance_m2_per_px2.empty()) {
      report.caveats.push_back(MarkerCaveat::kLargeSigma);
    } else {
      const Eigen::Matrix3d& c = adjustment.position_covariance_m2_per_px2[i];
      report.position_sigma_mm = 1e3 * sigma_px * c.diagonal().cwiseMax(0).cwiseSqrt();
      if (report.position_sigma_mm.maxCoeff() > options.max_position_sigma_mm) {
        report.caveats.push_back(MarkerCaveat::kLargeSigma);
      }
    }
  }
  if (only_ambiguous) report.caveats.push_back(MarkerCaveat::kOnlyAmbiguous);
  return report;
}

std::vector<std::size_t> views_of(const BuildProblem& problem, std::size_t marker) {
  std::vector<std::size_t> views;
  for (const BuildObservation& o : problem.observations) {
    // Observations come in view order; a marker printed twice has two in one view.
    if (o.marker == marker && (views.empty() || views.back() != o.view)) views.push_back(o.view);
  }
  return views;
}

// Step 5, and the map: the anchor first, then by family name and id.
MarkerMapBuild make_result(const BuildProblem& problem, const std::vector<MapBuildView>& views,
                           const internal::MapAdjustment& adjustment,
                           const std::vector<MovedMarker>& moved, const MapBuildOptions& options) {
  MarkerMapBuild build;
  Fit total;
  std::vector<Fit> view_fits(problem.views.size());
  std::vector<std::size_t> markers_used(problem.views.size(), 0);
  for (const BuildObservation& o : problem.observations) {
    if (!problem.in_use(o)) continue;
    const double rms_px = problem.observation_rms_px(o);
    add(total, rms_px);
    add(view_fits[o.view], rms_px);
    ++markers_used[o.view];
  }
  build.reprojection_rms_px = total.rms_px();
  build.corner_sigma_px = corner_sigma_px(problem, total, options.corner_sigma_px);

  std::vector<std::size_t> order(problem.markers.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const BuildMarker& ma = problem.markers[a];
    const BuildMarker& mb = problem.markers[b];
    return std::make_tuple(a != problem.anchor, ma.family->name(), ma.id) <
           std::make_tuple(b != problem.anchor, mb.family->name(), mb.id);
  });
  for (std::size_t i : order) {
    const BuildMarker& m = problem.markers[i];
    if (!m.placed || m.left_out) continue;
    build.map.add({m.family, m.id, m.side_m, m.map_from_marker, {}});
    build.markers.push_back(mapped_report(problem, i, adjustment, build.corner_sigma_px, options));
  }
  for (const MovedMarker& mm : moved) {
    const BuildMarker& m = problem.markers[mm.marker];
    build.markers.push_back({m.family,
                             m.id,
                             MarkerOutcome::kMoved,
                             views_of(problem, mm.marker),
                             mm.rms_px,
                             mm.disagreeing_views,
                             Eigen::Vector3d::Zero(),
                             {},
                             {}});
  }
  for (std::size_t i : order) {
    const BuildMarker& m = problem.markers[i];
    if (m.views_seen_twice.empty()) continue;
    build.markers.push_back({m.family,
                             m.id,
                             MarkerOutcome::kTwoPrints,
                             views_of(problem, i),
                             0,
                             {},
                             Eigen::Vector3d::Zero(),
                             {},
                             m.views_seen_twice});
  }
  for (std::size_t i : order) {
    const BuildMarker& m = problem.markers[i];
    if (m.placed || m.left_out) continue;
    build.markers.push_back({m.family,
                             m.id,
                             MarkerOutcome::kUnconnected,
                             views_of(problem, i),
                             0,
                             {},
                             Eigen::Vector3d::Zero(),
                             {},
                             {}});
  }
  for (std::size_t v = 0; v < problem.views.size(); ++v) {
    build.views.push_back({views[v].name, problem.views[v].posed, problem.views[v].camera_from_map,
                           markers_used[v], view_fits[v].rms_px()});
  }
  return build;
}

}  // namespace

void MapBuildOptions::validate() const {
  if (anchor_family == nullptr) throw InvalidArgument("MapBuildOptions::anchor_family is not set");
  if (!anchor_family->has_id(anchor_id)) {
    throw InvalidArgument("MapBuildOptions::anchor_id: " + std::string(anchor_family->name()) +
                          " has ids 0 to " + std::to_string(anchor_family->code_count() - 1) +
                          " (got " + std::to_string(anchor_id) + ")");
  }
  if (!side_m) throw InvalidArgument("MapBuildOptions::side_m is not set");
  const auto positive = [](double value, const char* field) {
    if (!(value > 0) || !std::isfinite(value)) {
      throw InvalidArgument(std::string("MapBuildOptions::") + field + " must be positive (got " +
                            std::to_string(value) + ")");
    }
  };
  positive(moved_rms_px, "moved_rms_px");
  positive(huber_px, "huber_px");
  positive(max_position_sigma_mm, "max_position_sigma_mm");
  positive(corner_sigma_px, "corner_sigma_px");
  view_pose.validate();
}

const char* describe(MarkerCaveat caveat) {
  switch (caveat) {
    case MarkerCaveat::kFewViews:
      return "seen in fewer than 2 views";
    case MarkerCaveat::kLargeSigma:
      return "large position uncertainty";
    case MarkerCaveat::kOnlyAmbiguous:
      return "only ever seen ambiguously (planar ambiguity)";
  }
  return "";
}

const char* describe(MarkerOutcome outcome) {
  switch (outcome) {
    case MarkerOutcome::kMapped:
      return "mapped";
    case MarkerOutcome::kMoved:
      return "left out: moved between photos, or two prints of its id (its views disagree)";
    case MarkerOutcome::kUnconnected:
      return "left out: no chain of views links it to the anchor";
    case MarkerOutcome::kTwoPrints:
      return "left out: two prints of its id (seen at two places in one photo)";
  }
  return "";
}

MarkerMapBuild build_marker_map(const Camera& camera, const std::vector<MapBuildView>& views,
                                const MapBuildOptions& options) {
  options.validate();
  if (views.size() < 2) {
    throw InvalidArgument("a map needs at least 2 images that overlap (got " +
                          std::to_string(views.size()) + ")");
  }
  BuildProblem problem = collect(camera, views, options);
  if (problem.markers.empty()) {
    throw InvalidArgument("no markers were found in any of the " + std::to_string(views.size()) +
                          " images; check the family and that the markers are in view");
  }
  problem.anchor = find_anchor(problem, options, views.size());
  const BuildMarker& anchor = problem.markers[problem.anchor];
  if (!anchor.views_seen_twice.empty()) {
    throw InvalidArgument("the anchor, " + marker_name(*anchor.family, anchor.id) +
                          ", is printed twice: " + views[anchor.views_seen_twice.front()].name +
                          " shows it at two places; remove one print, or choose another anchor");
  }

  std::vector<MovedMarker> moved;
  while (true) {
    internal::initialise_map(problem, options.view_pose);
    const internal::MapAdjustment adjustment =
        internal::adjust_map(problem, options.huber_px, true);
    std::optional<MovedMarker> worst = worst_moved_marker(problem, options.moved_rms_px);
    if (!worst) return make_result(problem, views, adjustment, moved, options);
    if (worst->marker == problem.anchor) {
      throw InvalidArgument(
          "the anchor's own corners disagree between the images by up to " +
          std::to_string(worst->rms_px) +
          " px RMS (it moved between photos, or two prints share its id); choose another anchor");
    }
    problem.markers[worst->marker].left_out = true;
    moved.push_back(std::move(*worst));
  }
}

}  // namespace waymark
