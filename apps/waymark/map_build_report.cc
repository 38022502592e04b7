#include "map_build_report.h"

#include <cstdio>
#include <ostream>
#include <string>

#include "json_arrays.h"

namespace waymark::cli {
namespace {

std::string fixed(double value, int digits) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

const char* status_name(MarkerOutcome outcome) {
  switch (outcome) {
    case MarkerOutcome::kMapped:
      return "mapped";
    case MarkerOutcome::kMoved:
      return "moved";
    case MarkerOutcome::kUnconnected:
      return "unconnected";
    case MarkerOutcome::kTwoPrints:
      return "two_prints";
  }
  return "";
}

std::string caveat_text(const MarkerBuildReport& m) {
  std::string text;
  for (MarkerCaveat c : m.caveats) {
    text += text.empty() ? "poorly constrained: " : "; ";
    text += describe(c);
  }
  return text;
}

void write_marker(std::ostream& out, const MarkerBuildReport& m,
                  const std::vector<ViewBuildReport>& views) {
  out << "  " << m.family->name() << " id " << m.id << ": ";
  if (m.outcome == MarkerOutcome::kUnconnected) {
    out << describe(m.outcome) << " (seen in " << m.views.size() << " views)\n";
    return;
  }
  if (m.outcome == MarkerOutcome::kTwoPrints) {
    out << describe(m.outcome) << ": in " << m.views_seen_twice.size() << " of " << m.views.size()
        << " views:";
    for (std::size_t view : m.views_seen_twice) out << " " << views[view].name;
    out << "\n";
    return;
  }
  if (m.outcome == MarkerOutcome::kMoved) {
    out << describe(m.outcome) << ": off by more than the threshold in "
        << m.disagreeing_views.size() << " of " << m.views.size() << " views:";
    for (const auto& [view, rms_px] : m.disagreeing_views) {
      out << " " << views[view].name << " (" << fixed(rms_px, 1) << " px)";
    }
    out << "\n";
    return;
  }
  out << m.views.size() << " views, " << fixed(m.reprojection_rms_px, 3) << " px RMS, ";
  if (m.position_sigma_mm.isZero()) {
    out << "the anchor";
  } else {
    out << "sigma " << fixed(m.position_sigma_mm.maxCoeff(), 3) << " mm";
  }
  const std::string caveats = caveat_text(m);
  if (!caveats.empty()) out << "; " << caveats;
  out << "\n";
}

}  // namespace

void write_map_build_report(std::ostream& out, const MarkerMapBuild& build) {
  out << "markers (" << build.map.markers().size() << " in the map, the first the anchor):\n";
  for (const MarkerBuildReport& m : build.markers) write_marker(out, m, build.views);
  out << "views:\n";
  for (const ViewBuildReport& v : build.views) {
    out << "  " << v.name << ": ";
    if (v.posed) {
      out << v.markers_used << " markers, " << fixed(v.reprojection_rms_px, 3) << " px RMS\n";
    } else {
      out << "left out: it sees no marker linked to the anchor\n";
    }
  }
  out << "reprojection RMS " << fixed(build.reprojection_rms_px, 3)
      << " px over every corner; position sigmas for corners good to "
      << fixed(build.corner_sigma_px, 3) << " px\n";
}

nlohmann::json map_build_json(const MarkerMapBuild& build) {
  nlohmann::json markers = nlohmann::json::array();
  for (const MarkerBuildReport& m : build.markers) {
    nlohmann::json record = {{"family", m.family->name()},
                             {"id", m.id},
                             {"status", status_name(m.outcome)},
                             {"views", m.views.size()}};
    if (m.outcome == MarkerOutcome::kMapped || m.outcome == MarkerOutcome::kMoved) {
      record["reprojection_rms_px"] = m.reprojection_rms_px;
    }
    if (m.outcome == MarkerOutcome::kMapped) {
      record["sigma_mm"] = to_array(m.position_sigma_mm);
      nlohmann::json caveats = nlohmann::json::array();
      for (MarkerCaveat c : m.caveats) caveats.push_back(describe(c));
      record["caveats"] = caveats;
    }
    if (m.outcome == MarkerOutcome::kMoved) {
      nlohmann::json disagreeing = nlohmann::json::array();
      for (const auto& [view, rms_px] : m.disagreeing_views) {
        disagreeing.push_back(
            {{"source", build.views[view].name}, {"reprojection_rms_px", rms_px}});
      }
      record["disagreeing_views"] = disagreeing;
    }
    if (m.outcome == MarkerOutcome::kTwoPrints) {
      nlohmann::json twice = nlohmann::json::array();
      for (std::size_t view : m.views_seen_twice) twice.push_back(build.views[view].name);
      record["views_seen_twice"] = twice;
    }
    markers.push_back(record);
  }
  nlohmann::json views = nlohmann::json::array();
  for (const ViewBuildReport& v : build.views) {
    views.push_back({{"source", v.name},
                     {"posed", v.posed},
                     {"markers_used", v.markers_used},
                     {"reprojection_rms_px", v.reprojection_rms_px}});
  }
  return {{"markers", markers},
          {"views", views},
          {"reprojection_rms_px", build.reprojection_rms_px},
          {"corner_sigma_px", build.corner_sigma_px}};
}

}  // namespace waymark::cli
