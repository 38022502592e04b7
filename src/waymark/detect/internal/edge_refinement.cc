#include <waymark/detect/internal/edge_refinement.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <vector>

#include <waymark/core/bilinear.h>
#include <waymark/detect/internal/line_fit.h>

namespace waymark::internal {
namespace {

// Fewer consistent profiles than this fraction of a side's means the side is not a clean edge.
constexpr double kMinProfileFraction = 0.3;
// Least dark-to-light step of an edge profile, grey levels.
constexpr double kMinStepGrey = 4;
// Profiles across a side: one per this many px of its length, 4..kMaxProfiles.
constexpr double kProfileSpacingPx = 1.5;
constexpr int kMaxProfiles = 48;
// A side whose edge width (its step over the steepest one-px difference across it) exceeds this
// is blurred: about 1.1..1.6 px for a sharp edge seen through square pixels, 2.5 sigma for a
// Gaussian blur of sigma px. Below it the area estimator is the more precise, above it the peak.
constexpr double kBlurredEdgeWidthPx = 2.2;
// The peak of a blurred edge's gradient: the part above this fraction of its typical height.
constexpr double kPeakFraction = 0.6;
// Sample spacing along a blurred side's profiles, px.
constexpr double kBlurredSampleSpacingPx = 0.5;
// The side is already known to this many px in the second pass.
constexpr double kFinalPassOffsetPx = 0.5;
// Half-width of the area window of a sharp edge in the second pass, px: it holds the whole step
// of an edge within kFinalPassOffsetPx; samples further out would only add noise.
constexpr int kSharpWindowPx = 2;
// Sharp sides of small cells (a reach of 1 or 2 px): profiles sampled every kSmallCellSpacingPx
// out to kSmallCellReachFraction of a cell (in whole steps), when that is at least
// kSmallCellMinReachPx. Unit samples out to 1 px stop inside a sharp step seen through bilinear
// lookup (which spreads it over +-1.5 px), and out to 2 px reach a 3 px cell's next edge.
constexpr double kSmallCellSpacingPx = 0.5;
constexpr double kSmallCellReachFraction = 0.6;
constexpr double kSmallCellMinReachPx = 1.5;

// The median of `values`, sorted partly in `scratch`.
double median(const std::vector<double>& values, std::vector<double>& scratch) {
  scratch.assign(values.begin(), values.end());
  const std::size_t mid = scratch.size() / 2;
  std::nth_element(scratch.begin(), scratch.begin() + static_cast<std::ptrdiff_t>(mid),
                   scratch.end());
  return scratch[mid];
}

// Levels are taken over a window of this many neighbouring profiles.
constexpr int kLevelWindow = 5;

// The median of values[lo, hi), at most kLevelWindow of them: an insertion sort on the stack (it
// runs several times per profile, where allocating or nth_element would cost more than the rest).
double window_median(const std::vector<double>& values, int lo, int hi) {
  std::array<double, kLevelWindow> window;
  int count = 0;
  for (int i = lo; i < hi; ++i) {
    const double v = values[static_cast<std::size_t>(i)];
    int k = count++;
    for (; k > 0 && window[static_cast<std::size_t>(k - 1)] > v; --k) {
      window[static_cast<std::size_t>(k)] = window[static_cast<std::size_t>(k - 1)];
    }
    window[static_cast<std::size_t>(k)] = v;
  }
  return window[static_cast<std::size_t>(count / 2)];
}

// A profile, dark end first, that falls again beyond its light peak by more than this fraction
// of its rise crosses a light band narrower than its reach: the margin of a marker printed close
// to the edge of a box face, the face beyond at another brightness.
constexpr double kFallAfterPeakFraction = 0.25;

// Such a profile is cut at its light peak: beyond it the greys are taken as the peak's, so that the
// step's estimators (levels from the profile's ends, the area under it) see the one edge and not
// the band's far side. A profile that keeps rising, or falls only by noise, is left as it is.
void cut_at_light_peak(std::span<double> greys) {
  if (greys.size() < 2) return;
  const auto peak = std::max_element(greys.begin(), greys.end());
  const double rise = *peak - greys.front();
  if (rise <= 0 || *peak - greys.back() <= kFallAfterPeakFraction * rise) return;
  std::fill(peak + 1, greys.end(), *peak);
}

int profile_count(double length_px) {
  return std::clamp(static_cast<int>(length_px / kProfileSpacingPx), 4, kMaxProfiles);
}

struct Profile {
  Eigen::Vector2d base;   // the point on the current side
  std::size_t first = 0;  // of its greys in the side's buffer, from the dark end to the light end,
                          // one per px
};

// measure_side()'s buffers, one set per thread, kept between calls: a side's dozen small vectors
// allocated afresh cost about a fifth of its measurement.
struct SideBuffers {
  std::vector<double> greys;
  std::vector<Profile> profiles;
  std::vector<double> dark_ends;
  std::vector<double> light_ends;
  std::vector<double> widths;
  std::vector<double> window_darks;
  std::vector<double> window_lights;
  std::vector<double> fine;
  std::vector<std::vector<double>> small_profiles;
  std::vector<double> small_darks;
  std::vector<double> small_lights;
  std::vector<Eigen::Vector2d> points;
  std::vector<double> residuals;
  std::vector<Eigen::Vector2d> inliers;
  std::vector<double> sorted;  // median()'s
};

// The edge's offset from the middle of `greys` (spaced `spacing` px, half-width `reach` px) from
// the area under its normalised step: a step at offset e covers (reach - e) / spacing + 0.5 of the
// samples. Unbiased for any symmetric blur and for the box filter of a sensor pixel, unlike a
// gradient peak or a threshold crossing between pixels, as long as the samples hold the whole step.
double area_offset(std::span<const double> greys, double reach, double spacing, double dark,
                   double step) {
  double area = 0;
  for (double grey : greys) area += (grey - dark) / step;
  return reach + 0.5 * spacing - spacing * area;
}

// The edge's offset from the middle of `greys` (spaced `spacing` px, half-width `reach` px): the
// centroid of the part of the gradient's peak above `threshold` (grey per sample), the gradient
// interpolated linearly between samples so the centroid moves smoothly with the edge. A blurred
// edge's profile reaches into the neighbouring edges (the next cell inward, the quiet zone's far
// edge outward), which bias any estimate that integrates the whole profile; the peak's top is the
// part least touched by them, and is symmetric under any symmetric blur (Gaussian, motion,
// defocus). The peak is searched within `limit` px of the middle; nullopt when its top is not
// inside.
std::optional<double> peak_offset(std::span<const double> greys, double spacing, double reach,
                                  double limit, double threshold) {
  const int m = static_cast<int>(greys.size()) - 1;
  if (m < 3) return std::nullopt;
  auto gradient = [&](int j) {
    return greys[static_cast<std::size_t>(j) + 1] - greys[static_cast<std::size_t>(j)];
  };
  auto position = [&](int j) { return -reach + (j + 0.5) * spacing; };
  int best = -1;
  for (int j = 0; j < m; ++j) {
    if (std::abs(position(j)) <= limit && (best < 0 || gradient(j) > gradient(best))) best = j;
  }
  if (best < 0) return std::nullopt;
  const double top = gradient(best);
  if (top <= 0) return std::nullopt;
  // A noisy profile's own peak would set a noisy threshold; the side's typical one is steadier.
  const double level = std::min(threshold, 0.95 * top);
  int lo = best;
  int hi = best;
  while (lo > 0 && gradient(lo - 1) > level) --lo;
  while (hi + 1 < m && gradient(hi + 1) > level) ++hi;
  if (lo == 0 || hi == m - 1) return std::nullopt;
  double mass = 0;
  double moment = 0;
  for (int j = lo - 1; j <= hi; ++j) {
    double xa = position(j);
    double xb = xa + spacing;
    double ua = gradient(j) - level;
    double ub = gradient(j + 1) - level;
    if (ua < 0) {
      xa += spacing * -ua / (ub - ua);
      ua = 0;
    } else if (ub < 0) {
      xb = xa + spacing * ua / (ua - ub);
      ub = 0;
    }
    mass += 0.5 * (ua + ub) * (xb - xa);
    moment += (xb - xa) * (ua * (2 * xa + xb) + ub * (xa + 2 * xb)) / 6;
  }
  if (mass <= 0) return std::nullopt;
  return moment / mass;
}

// The measured line of the side from a to b (clockwise quad, so the outward normal is (dy, -dx)).
std::optional<Line2> measure_side(const cv::Mat& gray, const Eigen::Vector2d& a,
                                  const Eigen::Vector2d& b, bool dark_inside, int reach_px,
                                  double cell_px, double max_offset_px, bool allow_peak,
                                  bool& used_peak) {
  const GrayImageView image = view_of(gray);
  if (reach_px < 1) return std::nullopt;
  const Eigen::Vector2d along = b - a;
  const double length = along.norm();
  if (length < 2) return std::nullopt;
  const Eigen::Vector2d outward = Eigen::Vector2d(along.y(), -along.x()) / length;
  // Dark to light: outward for a dark square, inward for a light one.
  const Eigen::Vector2d to_light = dark_inside ? outward : Eigen::Vector2d(-outward);
  const int count = profile_count(length);

  thread_local SideBuffers buffers;
  // Every profile's greys in one buffer (a side has up to kMaxProfiles of them).
  const std::size_t samples = static_cast<std::size_t>(2 * reach_px + 1);
  std::vector<double>& grey_buffer = buffers.greys;
  grey_buffer.clear();
  auto greys_of = [&](const Profile& profile) {
    return std::span<const double>(grey_buffer).subspan(profile.first, samples);
  };
  std::vector<Profile>& profiles = buffers.profiles;
  profiles.clear();
  std::vector<double>& dark_ends = buffers.dark_ends;
  std::vector<double>& light_ends = buffers.light_ends;
  dark_ends.clear();
  light_ends.clear();
  for (int i = 0; i < count; ++i) {
    const double t = 0.1 + 0.8 * (i + 0.5) / count;
    Profile profile;
    profile.base = a + t * along;
    profile.first = grey_buffer.size();
    bool inside = true;
    for (int k = -reach_px; k <= reach_px && inside; ++k) {
      const Eigen::Vector2d p = profile.base + k * to_light;
      const std::optional<double> grey = bilinear_or_none(image, p.x(), p.y());
      if (!grey)
        inside = false;
      else
        grey_buffer.push_back(*grey);
    }
    if (!inside) {
      grey_buffer.resize(profile.first);
      continue;
    }
    cut_at_light_peak(std::span<double>(grey_buffer).subspan(profile.first, samples));
    dark_ends.push_back(greys_of(profile).front());
    light_ends.push_back(greys_of(profile).back());
    profiles.push_back(profile);
  }
  const int min_profiles = std::max(3, static_cast<int>(kMinProfileFraction * count));
  if (static_cast<int>(profiles.size()) < min_profiles) return std::nullopt;
  // Dark and light levels from the profiles around each one (a window of five): robust to noise,
  // yet they follow a shadow edge or a light gradient along the side.
  // An occluder over the side gives profiles of a weak step; they must show a good part of the
  // side's typical step.
  const double side_step = median(light_ends, buffers.sorted) - median(dark_ends, buffers.sorted);
  if (side_step < kMinStepGrey) return std::nullopt;
  const int n = static_cast<int>(profiles.size());
  std::vector<double>& widths = buffers.widths;
  widths.clear();
  for (const Profile& profile : profiles) {
    const std::span<const double> greys = greys_of(profile);
    double steepest = 0;
    for (std::size_t k = 0; k + 1 < greys.size(); ++k) {
      steepest = std::max(steepest, greys[k + 1] - greys[k]);
    }
    widths.push_back(steepest > 0 ? side_step / steepest : 2 * reach_px + 1.0);
  }
  const double width_px = median(widths, buffers.sorted);
  const bool final_pass = max_offset_px <= kFinalPassOffsetPx;
  // Three samples cannot show a peak's top: a side that short keeps the area estimate.
  const bool blurred = allow_peak && reach_px >= 2 && width_px > kBlurredEdgeWidthPx;
  used_peak = blurred;
  const double limit_px = std::min<double>(reach_px, max_offset_px);
  // Once the side is known to within kFinalPassOffsetPx, a sharp step lies within
  // kSharpWindowPx of the base.
  const int window_px = final_pass ? std::min(reach_px, kSharpWindowPx) : reach_px;
  const int skip = reach_px - window_px;
  // The window's dark and light ends per profile.
  std::vector<double>& window_darks = buffers.window_darks;
  std::vector<double>& window_lights = buffers.window_lights;
  window_darks.clear();
  window_lights.clear();
  if (skip > 0) {
    for (const Profile& profile : profiles) {
      const std::span<const double> greys = greys_of(profile);
      window_darks.push_back(greys[static_cast<std::size_t>(skip)]);
      window_lights.push_back(greys[greys.size() - 1 - static_cast<std::size_t>(skip)]);
    }
  }
  const int fine_half = static_cast<int>(std::lround(reach_px / kBlurredSampleSpacingPx));
  std::vector<double>& fine = buffers.fine;
  const double small_reach_px =
      std::floor(kSmallCellReachFraction * cell_px / kSmallCellSpacingPx) * kSmallCellSpacingPx;
  const bool small_cells = !blurred && reach_px <= 2 && small_reach_px >= kSmallCellMinReachPx;
  // The small cells' profiles, and their dark and light ends (empty: partly outside the image).
  std::vector<std::vector<double>>& small_profiles = buffers.small_profiles;
  std::vector<double>& small_darks = buffers.small_darks;
  std::vector<double>& small_lights = buffers.small_lights;
  small_darks.clear();
  small_lights.clear();
  if (small_cells) {
    const int half = static_cast<int>(std::lround(small_reach_px / kSmallCellSpacingPx));
    small_profiles.resize(profiles.size());
    for (std::size_t i = 0; i < profiles.size(); ++i) {
      std::vector<double>& greys = small_profiles[i];
      greys.clear();
      for (int k = -half; k <= half; ++k) {
        const Eigen::Vector2d p = profiles[i].base + (k * kSmallCellSpacingPx) * to_light;
        const std::optional<double> grey = bilinear_or_none(image, p.x(), p.y());
        if (!grey) {
          greys.clear();
          break;
        }
        greys.push_back(*grey);
      }
      cut_at_light_peak(greys);
      small_darks.push_back(greys.empty() ? dark_ends[i] : greys.front());
      small_lights.push_back(greys.empty() ? light_ends[i] : greys.back());
    }
  }
  std::vector<Eigen::Vector2d>& points = buffers.points;
  points.clear();
  for (int i = 0; i < n; ++i) {
    const Profile& profile = profiles[static_cast<std::size_t>(i)];
    const std::span<const double> greys = greys_of(profile);
    const int lo = std::max(0, std::min(i - kLevelWindow / 2, n - kLevelWindow));
    const int hi = std::min(n, lo + kLevelWindow);
    const double dark = window_median(dark_ends, lo, hi);
    const double light = window_median(light_ends, lo, hi);
    const double step = light - dark;
    if (step < std::max(kMinStepGrey, 0.5 * side_step)) continue;
    // A profile whose own ends do not show the local step crosses an occluder or a smudge.
    if (greys.back() - greys.front() < 0.5 * step) continue;
    std::optional<double> peak;
    if (blurred) {
      fine.clear();
      for (int k = -fine_half; k <= fine_half; ++k) {
        const Eigen::Vector2d p = profile.base + (k * kBlurredSampleSpacingPx) * to_light;
        const std::optional<double> grey = bilinear_or_none(image, p.x(), p.y());
        if (!grey) break;
        fine.push_back(*grey);
      }
      cut_at_light_peak(fine);
      if (static_cast<int>(fine.size()) == 2 * fine_half + 1) {
        // The side's typical peak height, scaled to this profile's step and sample spacing.
        const double threshold = kPeakFraction * kBlurredSampleSpacingPx * step / width_px;
        peak = peak_offset(fine, kBlurredSampleSpacingPx, reach_px, limit_px, threshold);
      }
    }
    double offset = 0;
    if (small_cells) {
      const std::vector<double>& small = small_profiles[static_cast<std::size_t>(i)];
      if (small.empty()) continue;
      const double small_dark = window_median(small_darks, lo, hi);
      const double small_light = window_median(small_lights, lo, hi);
      if (small_light - small_dark < kMinStepGrey) continue;
      offset = area_offset(small, small_reach_px, kSmallCellSpacingPx, small_dark,
                           small_light - small_dark);
    } else if (peak) {
      offset = *peak;
    } else if (blurred) {
      // A blur wider than the profile (strong motion across a small marker) shows no peak top
      // inside it; the area estimate is the better one left.
      offset = area_offset(greys, reach_px, 1, dark, step);
    } else {
      double window_dark = dark;
      double window_light = light;
      if (skip > 0) {
        window_dark = window_median(window_darks, lo, hi);
        window_light = window_median(window_lights, lo, hi);
        if (window_light - window_dark < kMinStepGrey) continue;
      }
      offset = area_offset(greys.subspan(static_cast<std::size_t>(skip),
                                         static_cast<std::size_t>(2 * window_px + 1)),
                           window_px, 1, window_dark, window_light - window_dark);
    }
    // The edge of an occluder within the border cell lies off the side's line; the quad is
    // already known to about max_offset_px.
    if (std::abs(offset) > limit_px) continue;
    points.push_back(profile.base + offset * to_light);
  }
  if (static_cast<int>(points.size()) < min_profiles) return std::nullopt;

  std::optional<Line2> line = fit_line(points);
  for (int pass = 0; pass < 2 && line; ++pass) {
    std::vector<double>& residuals = buffers.residuals;
    residuals.clear();
    for (const Eigen::Vector2d& p : points) residuals.push_back(std::abs(line->signed_distance(p)));
    const double limit = std::max(0.25, 2.5 * 1.4826 * median(residuals, buffers.sorted));
    std::vector<Eigen::Vector2d>& inliers = buffers.inliers;
    inliers.clear();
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
    const double cell_px = depth_px / border_cells;
    const int reach_px = std::min(5, static_cast<int>(0.75 * cell_px));
    const int reach = std::max(1, reach_px);
    bool used_peak = false;
    std::optional<Line2> line =
        measure_side(gray, a, b, dark_inside, reach, cell_px, max_offset_px, true, used_peak);
    // A blurred side too faint or too thin for the peak estimate may still give the area one.
    if (!line && used_peak) {
      line = measure_side(gray, a, b, dark_inside, reach, cell_px, max_offset_px, false, used_peak);
    }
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
  if (refined) {
    refined = refine_once(gray, *refined, dark_inside, border_cells, kFinalPassOffsetPx);
  }
  if (!refined) return std::nullopt;
  for (int k = 0; k < 4; ++k) {
    if (((*refined)[k] - quad[k]).norm() > max_shift_px) return std::nullopt;
  }
  if (signed_area2(*refined) <= 0) return std::nullopt;
  return refined;
}

}  // namespace waymark::internal
