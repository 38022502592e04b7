#include <waymark/detect/internal/edge_refinement.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <waymark/core/bilinear.h>
#include <waymark/detect/internal/line_fit.h>

namespace waymark::internal {
namespace {

// Fewer consistent profiles than this fraction of a side's means the side is not a clean edge.
constexpr double kMinProfileFraction = 0.3;
// Least dark-to-light step of an edge profile, grey levels.
constexpr double kMinStepGrey = 4;

double median(std::vector<double> values) {
  const std::size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid), values.end());
  return values[mid];
}

// Profiles across a side of `length_px`: one per 1.5 px, 4..48.
int profile_count(double length_px) { return std::clamp(static_cast<int>(length_px / 1.5), 4, 48); }

struct Profile {
  Eigen::Vector2d base;       // the point on the current side
  std::vector<double> greys;  // from the dark end to the light end, one per px
};

// The measured line of the side from a to b (clockwise quad, so the outward normal is (dy, -dx)).
std::optional<Line2> measure_side(const cv::Mat& gray, const Eigen::Vector2d& a,
                                  const Eigen::Vector2d& b, bool dark_inside, int reach_px,
                                  double max_offset_px) {
  const GrayImageView image = view_of(gray);
  if (reach_px < 1) return std::nullopt;
  const Eigen::Vector2d along = b - a;
  const double length = along.norm();
  if (length < 2) return std::nullopt;
  const Eigen::Vector2d outward = Eigen::Vector2d(along.y(), -along.x()) / length;
  // Dark to light: outward for a dark square, inward for a light one.
  const Eigen::Vector2d to_light = dark_inside ? outward : Eigen::Vector2d(-outward);
  const int count = profile_count(length);

  std::vector<Profile> profiles;
  profiles.reserve(static_cast<std::size_t>(count));
  std::vector<double> dark_ends;
  std::vector<double> light_ends;
  for (int i = 0; i < count; ++i) {
    const double t = 0.1 + 0.8 * (i + 0.5) / count;
    Profile profile;
    profile.base = a + t * along;
    bool inside = true;
    for (int k = -reach_px; k <= reach_px && inside; ++k) {
      const Eigen::Vector2d p = profile.base + k * to_light;
      const std::optional<double> grey = bilinear_or_none(image, p.x(), p.y());
      if (!grey)
        inside = false;
      else
        profile.greys.push_back(*grey);
    }
    if (!inside) continue;
    dark_ends.push_back(profile.greys.front());
    light_ends.push_back(profile.greys.back());
    profiles.push_back(std::move(profile));
  }
  const int min_profiles = std::max(3, static_cast<int>(kMinProfileFraction * count));
  if (static_cast<int>(profiles.size()) < min_profiles) return std::nullopt;
  // Dark and light levels from the profiles around each one (a window of five): robust to noise,
  // yet they follow a shadow edge or a light gradient along the side.
  // An occluder over the side gives profiles of a weak step; they must show a good part of the
  // side's typical step.
  const double side_step = median(light_ends) - median(dark_ends);
  if (side_step < kMinStepGrey) return std::nullopt;
  const int n = static_cast<int>(profiles.size());
  std::vector<Eigen::Vector2d> points;
  points.reserve(profiles.size());
  for (int i = 0; i < n; ++i) {
    const Profile& profile = profiles[static_cast<std::size_t>(i)];
    const int lo = std::max(0, std::min(i - 2, n - 5));
    const int hi = std::min(n, lo + 5);
    const double dark = median({dark_ends.begin() + lo, dark_ends.begin() + hi});
    const double light = median({light_ends.begin() + lo, light_ends.begin() + hi});
    const double step = light - dark;
    if (step < std::max(kMinStepGrey, 0.5 * side_step)) continue;
    // A profile whose own ends do not show the local step crosses an occluder or a smudge.
    if (profile.greys.back() - profile.greys.front() < 0.5 * step) continue;
    double area = 0;
    for (double grey : profile.greys) area += (grey - dark) / step;
    // A step at offset e from the base covers reach - e + 0.5 of the unit-spaced samples.
    const double offset = reach_px + 0.5 - area;
    // The edge of an occluder within the border cell lies off the side's line; the quad is
    // already known to about max_offset_px.
    if (std::abs(offset) > std::min<double>(reach_px, max_offset_px)) continue;
    points.push_back(profile.base + offset * to_light);
  }
  if (static_cast<int>(points.size()) < min_profiles) return std::nullopt;

  std::optional<Line2> line = fit_line(points);
  for (int pass = 0; pass < 2 && line; ++pass) {
    std::vector<double> residuals;
    residuals.reserve(points.size());
    for (const Eigen::Vector2d& p : points) residuals.push_back(std::abs(line->signed_distance(p)));
    const double limit = std::max(0.25, 2.5 * 1.4826 * median(residuals));
    std::vector<Eigen::Vector2d> inliers;
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (residuals[i] <= limit) inliers.push_back(points[i]);
    }
    if (static_cast<int>(inliers.size()) < min_profiles) return std::nullopt;
    line = fit_line(inliers);
  }
  return line;
}

std::optional<Quad> refine_once(const cv::Mat& gray, const Quad& quad, bool dark_inside,
                                int border_cells, double max_offset_px) {
  std::array<Line2, 4> lines;
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d& a = quad[k];
    const Eigen::Vector2d& b = quad[(k + 1) % 4];
    // The border cell's depth across this side (a tilted marker's cells are thin one way):
    // the far side's mean distance from this side's line, per cell. Samples reach up to about
    // one cell minus half a pixel on either side of the edge, beyond which bilinear samples
    // would mix in the next cell.
    const Line2 side = Line2::through(a, b);
    const double depth_px = 0.5 * (std::abs(side.signed_distance(quad[(k + 2) % 4])) +
                                   std::abs(side.signed_distance(quad[(k + 3) % 4])));
    const int reach_px = std::min(5, static_cast<int>(0.75 * depth_px / border_cells));
    const std::optional<Line2> line =
        measure_side(gray, a, b, dark_inside, std::max(1, reach_px), max_offset_px);
    if (!line) return std::nullopt;
    lines[static_cast<std::size_t>(k)] = *line;
  }
  Quad refined;
  for (int k = 0; k < 4; ++k) {
    const std::optional<Eigen::Vector2d> corner = intersect(lines[(k + 3) % 4], lines[k]);
    if (!corner) return std::nullopt;
    refined[static_cast<std::size_t>(k)] = *corner;
  }
  return refined;
}

}  // namespace

std::optional<Quad> refine_quad(const cv::Mat& gray, const Quad& quad, bool dark_inside,
                                int border_cells, double max_shift_px) {
  std::optional<Quad> refined = refine_once(gray, quad, dark_inside, border_cells, max_shift_px);
  if (refined) refined = refine_once(gray, *refined, dark_inside, border_cells, 0.5);
  if (!refined) return std::nullopt;
  for (int k = 0; k < 4; ++k) {
    if (((*refined)[k] - quad[k]).norm() > max_shift_px) return std::nullopt;
  }
  if (signed_area2(*refined) <= 0) return std::nullopt;
  return refined;
}

}  // namespace waymark::internal
