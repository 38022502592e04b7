#include <waymark/detect/internal/edge_refinement.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <vector>

#include <waymark/core/bilinear.h>
#include <waymark/core/statistics.h>
#include <waymark/detect/internal/line_fit.h>
#include <waymark/detect/internal/median_of_five.h>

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
// Half the unit profiles' spacing, so that every other sample of a blurred side's profile is one
// of its unit profile's, sampled already.
constexpr int kBlurredSamplesPerPx = 2;
constexpr double kBlurredSampleSpacingPx = 1.0 / kBlurredSamplesPerPx;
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

// Levels are taken over a window of this many neighbouring profiles.
constexpr int kLevelWindow = 5;

// The median of values[lo, hi), at most kLevelWindow of them. It runs several times per profile,
// where allocating or nth_element would cost more than the rest of the side's measurement: a full
// window by a min/max network, a shorter one by an insertion sort on the stack.
double window_median(const std::vector<double>& values, int lo, int hi) {
  static_assert(kLevelWindow == 5, "median_of_five is for windows of five");
  if (hi - lo == kLevelWindow) return median_of_five(values.data() + lo);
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
  std::vector<double> uncut_greys;  // the same before cut_at_light_peak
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
  std::vector<double> far_offsets;  // edge offsets beyond the pass's limit
  std::vector<Eigen::Vector2d> inliers;
  std::vector<double> sorted;  // upper_median()'s scratch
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

// One side to measure: from a to b on a clockwise quad (so the outward normal is (dy, -dx)).
struct SideQuery {
  Eigen::Vector2d a;
  Eigen::Vector2d b;
  bool dark_inside = true;
  int reach_px = 1;          // the profiles' half-length
  double cell_px = 0;        // the border cell's depth across the side
  double max_offset_px = 0;  // how far the side may be off
  bool allow_peak = true;    // whether a blurred side may use the peak estimator
  bool may_recentre = true;  // whether a final pass may measure again about a shifted line
};

// A final pass whose profiles agree on a line up to this far beyond kFinalPassOffsetPx is measured
// again about that line (measure_side).
constexpr double kMaxRecentrePx = 1.5;

// The side's frame: profiles start at a + t * along and run dark to light along to_light
// (outward for a dark square, inward for a light one).
struct SideFrame {
  Eigen::Vector2d a;
  Eigen::Vector2d along;
  Eigen::Vector2d to_light;
};

// Stage 1: `count` profiles of 2 * reach_px + 1 samples, one per px, spread over the side's
// middle 80 %; those partly outside the image are left out. Each is cut at its light peak.
void sample_profiles(const GrayImageView& image, const SideFrame& frame, int count, int reach_px,
                     SideBuffers& buffers) {
  const std::size_t samples = static_cast<std::size_t>(2 * reach_px + 1);
  buffers.greys.clear();
  buffers.uncut_greys.clear();
  buffers.profiles.clear();
  buffers.dark_ends.clear();
  buffers.light_ends.clear();
  for (int i = 0; i < count; ++i) {
    const double t = 0.1 + 0.8 * (i + 0.5) / count;
    Profile profile;
    profile.base = frame.a + t * frame.along;
    profile.first = buffers.greys.size();
    buffers.greys.resize(profile.first + samples);
    double* greys = &buffers.greys[profile.first];
    if (!sample_line(image, profile.base.x(), profile.base.y(), frame.to_light.x(),
                     frame.to_light.y(), 1, -reach_px, reach_px, greys)) {
      buffers.greys.resize(profile.first);
      continue;
    }
    buffers.uncut_greys.insert(buffers.uncut_greys.end(), greys, greys + samples);
    cut_at_light_peak(std::span<double>(greys, samples));
    buffers.dark_ends.push_back(greys[0]);
    buffers.light_ends.push_back(greys[samples - 1]);
    buffers.profiles.push_back(profile);
  }
}

// Stage 2: the side's typical step (light ends' median minus dark ends') and edge width (the step
// over the steepest one-px difference, median over the profiles); nullopt for a step too weak to
// be an edge.
struct SideEdge {
  double step_grey = 0;
  double width_px = 0;
};
std::optional<SideEdge> side_edge(SideBuffers& buffers, int reach_px) {
  SideEdge edge;
  edge.step_grey = upper_median(buffers.light_ends, buffers.sorted) -
                   upper_median(buffers.dark_ends, buffers.sorted);
  if (edge.step_grey < kMinStepGrey) return std::nullopt;
  const std::size_t samples = static_cast<std::size_t>(2 * reach_px + 1);
  buffers.widths.clear();
  for (const Profile& profile : buffers.profiles) {
    const double* greys = &buffers.greys[profile.first];
    double steepest = 0;
    for (std::size_t k = 0; k + 1 < samples; ++k)
      steepest = std::max(steepest, greys[k + 1] - greys[k]);
    buffers.widths.push_back(steepest > 0 ? edge.step_grey / steepest : 2 * reach_px + 1.0);
  }
  edge.width_px = upper_median(buffers.widths, buffers.sorted);
  return edge;
}

// How a side's edge points are estimated (edge_refinement.h).
enum class Estimator {
  kArea,        // the area under the step, over the profile or its window around the side
  kSmallCells,  // the same on half-px profiles reaching into a small cell
  kPeak,        // the top of the gradient's peak on half-px profiles (blurred sides)
};

// Stage 3: each profile's edge point, from the levels of the profiles around it.
class EdgePoints {
 public:
  EdgePoints(const GrayImageView& image, const SideQuery& query, const SideFrame& frame,
             const SideEdge& edge, SideBuffers& buffers)
      : image_(image), query_(query), frame_(frame), edge_(edge), buffers_(buffers) {
    const bool final_pass = query.max_offset_px <= kFinalPassOffsetPx;
    const int reach = query.reach_px;
    // Three samples cannot show a peak's top: a side that short keeps the area estimate.
    const double small_reach_px =
        std::floor(kSmallCellReachFraction * query.cell_px / kSmallCellSpacingPx) *
        kSmallCellSpacingPx;
    if (query.allow_peak && reach >= 2 && edge.width_px > kBlurredEdgeWidthPx) {
      estimator_ = Estimator::kPeak;
    } else if (reach <= 2 && small_reach_px >= kSmallCellMinReachPx) {
      estimator_ = Estimator::kSmallCells;
      small_half_ = static_cast<int>(std::lround(small_reach_px / kSmallCellSpacingPx));
      small_reach_px_ = small_reach_px;
    }
    limit_px_ = std::min<double>(reach, query.max_offset_px);
    // Once the side is known to within kFinalPassOffsetPx, a sharp step lies within
    // kSharpWindowPx of the base.
    window_px_ = final_pass ? std::min(reach, kSharpWindowPx) : reach;
    fine_half_ = kBlurredSamplesPerPx * reach;
  }

  Estimator estimator() const { return estimator_; }

  // The edge points of every profile that shows the side's step, into buffers.points.
  void measure() {
    if (estimator_ == Estimator::kSmallCells) sample_small_profiles();
    if (estimator_ == Estimator::kArea) window_ends();
    const int n = static_cast<int>(buffers_.profiles.size());
    buffers_.points.clear();
    buffers_.far_offsets.clear();
    for (int i = 0; i < n; ++i) {
      const int lo = std::max(0, std::min(i - kLevelWindow / 2, n - kLevelWindow));
      const int hi = std::min(n, lo + kLevelWindow);
      const std::optional<double> offset = profile_offset(i, lo, hi);
      if (!offset) continue;
      // The edge of an occluder within the border cell lies off the side's line; the quad is
      // already known to about max_offset_px.
      if (std::abs(*offset) > limit_px_) {
        buffers_.far_offsets.push_back(*offset);
        continue;
      }
      buffers_.points.push_back(buffers_.profiles[static_cast<std::size_t>(i)].base +
                                *offset * frame_.to_light);
    }
  }

 private:
  std::span<const double> greys_of(std::size_t i) const {
    return std::span<const double>(buffers_.greys)
        .subspan(buffers_.profiles[i].first, static_cast<std::size_t>(2 * query_.reach_px + 1));
  }

  // The sharp estimator's window: its dark and light ends per profile.
  void window_ends() {
    const int skip = query_.reach_px - window_px_;
    buffers_.window_darks.clear();
    buffers_.window_lights.clear();
    if (skip == 0) return;
    for (std::size_t i = 0; i < buffers_.profiles.size(); ++i) {
      const std::span<const double> greys = greys_of(i);
      buffers_.window_darks.push_back(greys[static_cast<std::size_t>(skip)]);
      buffers_.window_lights.push_back(greys[greys.size() - 1 - static_cast<std::size_t>(skip)]);
    }
  }

  // The small cells' profiles and their dark and light ends (empty: partly outside the image,
  // whose ends are then the unit profile's).
  void sample_small_profiles() {
    buffers_.small_profiles.resize(buffers_.profiles.size());
    buffers_.small_darks.clear();
    buffers_.small_lights.clear();
    for (std::size_t i = 0; i < buffers_.profiles.size(); ++i) {
      std::vector<double>& greys = buffers_.small_profiles[i];
      greys.resize(static_cast<std::size_t>(2 * small_half_ + 1));
      const Eigen::Vector2d& base = buffers_.profiles[i].base;
      if (!sample_line(image_, base.x(), base.y(), frame_.to_light.x(), frame_.to_light.y(),
                       kSmallCellSpacingPx, -small_half_, small_half_, greys.data())) {
        greys.clear();
      }
      cut_at_light_peak(greys);
      buffers_.small_darks.push_back(greys.empty() ? buffers_.dark_ends[i] : greys.front());
      buffers_.small_lights.push_back(greys.empty() ? buffers_.light_ends[i] : greys.back());
    }
  }

  // Profile i's edge offset along to_light, its levels from profiles lo..hi-1; nullopt for a
  // profile that does not show the side's step.
  std::optional<double> profile_offset(int i, int lo, int hi) {
    const std::size_t index = static_cast<std::size_t>(i);
    const std::span<const double> greys = greys_of(index);
    const double dark = window_median(buffers_.dark_ends, lo, hi);
    const double light = window_median(buffers_.light_ends, lo, hi);
    const double step = light - dark;
    if (step < std::max(kMinStepGrey, 0.5 * edge_.step_grey)) return std::nullopt;
    // A profile whose own ends do not show the local step crosses an occluder or a smudge.
    if (greys.back() - greys.front() < 0.5 * step) return std::nullopt;
    switch (estimator_) {
      case Estimator::kPeak:
        if (const std::optional<double> peak = peak_offset_of(buffers_.profiles[index], step)) {
          return peak;
        }
        // A blur wider than the profile (strong motion across a small marker) shows no peak top
        // inside it; the area estimate is the better one left.
        return area_offset(greys, query_.reach_px, 1, dark, step);
      case Estimator::kSmallCells: {
        const std::vector<double>& small = buffers_.small_profiles[index];
        if (small.empty()) return std::nullopt;
        const double small_dark = window_median(buffers_.small_darks, lo, hi);
        const double small_light = window_median(buffers_.small_lights, lo, hi);
        if (small_light - small_dark < kMinStepGrey) return std::nullopt;
        return area_offset(small, small_reach_px_, kSmallCellSpacingPx, small_dark,
                           small_light - small_dark);
      }
      case Estimator::kArea:
        break;
    }
    const int skip = query_.reach_px - window_px_;
    double window_dark = dark;
    double window_light = light;
    if (skip > 0) {
      window_dark = window_median(buffers_.window_darks, lo, hi);
      window_light = window_median(buffers_.window_lights, lo, hi);
      if (window_light - window_dark < kMinStepGrey) return std::nullopt;
    }
    return area_offset(
        greys.subspan(static_cast<std::size_t>(skip), static_cast<std::size_t>(2 * window_px_ + 1)),
        window_px_, 1, window_dark, window_light - window_dark);
  }

  // The blurred estimator's offset on a half-px profile through `profile`'s base. Its samples at
  // whole px are the unit profile's (the same positions, bit for bit: k * 0.5 = k / 2 exactly for
  // even k), and those between lie between two samples already inside the image.
  std::optional<double> peak_offset_of(const Profile& profile, double step) {
    static_assert(kBlurredSamplesPerPx == 2, "every other fine sample is a unit sample");
    std::vector<double>& fine = buffers_.fine;
    fine.resize(static_cast<std::size_t>(2 * fine_half_ + 1));
    const double* unit = &buffers_.uncut_greys[profile.first];
    const Eigen::Vector2d& base = profile.base;
    const Eigen::Vector2d& to_light = frame_.to_light;
    for (int k = -fine_half_; k <= fine_half_; ++k) {
      const std::size_t i = static_cast<std::size_t>(k + fine_half_);
      if (i % 2 == 0) {
        fine[i] = unit[i / 2];
      } else {
        const double t = k * kBlurredSampleSpacingPx;
        fine[i] = sample_bilinear(image_, base.x() + t * to_light.x(), base.y() + t * to_light.y());
      }
    }
    cut_at_light_peak(fine);
    // The side's typical peak height, scaled to this profile's step and sample spacing.
    const double threshold = kPeakFraction * kBlurredSampleSpacingPx * step / edge_.width_px;
    return peak_offset(fine, kBlurredSampleSpacingPx, query_.reach_px, limit_px_, threshold);
  }

  const GrayImageView& image_;
  const SideQuery& query_;
  const SideFrame& frame_;
  const SideEdge& edge_;
  SideBuffers& buffers_;
  Estimator estimator_ = Estimator::kArea;
  double limit_px_ = 0;
  int window_px_ = 0;
  int fine_half_ = 0;
  int small_half_ = 0;
  double small_reach_px_ = 0;
};

// Stage 4: the least-squares line of the points, refitted twice without those more than 2.5
// robust sigmas (and 0.25 px) off it; nullopt when fewer than `min_points` remain.
std::optional<Line2> fit_side_line(SideBuffers& buffers, int min_points) {
  if (static_cast<int>(buffers.points.size()) < min_points) return std::nullopt;
  std::optional<Line2> line = fit_line(buffers.points);
  for (int pass = 0; pass < 2 && line; ++pass) {
    buffers.residuals.clear();
    for (const Eigen::Vector2d& p : buffers.points) {
      buffers.residuals.push_back(std::abs(line->signed_distance(p)));
    }
    const double limit =
        std::max(0.25, 2.5 * 1.4826 * upper_median(buffers.residuals, buffers.sorted));
    buffers.inliers.clear();
    for (std::size_t i = 0; i < buffers.points.size(); ++i) {
      if (buffers.residuals[i] <= limit) buffers.inliers.push_back(buffers.points[i]);
    }
    if (static_cast<int>(buffers.inliers.size()) < min_points) return std::nullopt;
    line = fit_line(buffers.inliers);
  }
  return line;
}

// A side's measured line, and whether it was measured as blurred (by the peak estimator).
struct MeasuredSide {
  std::optional<Line2> line;
  bool blurred = false;
};

MeasuredSide measure_side(const cv::Mat& gray, const SideQuery& query) {
  const GrayImageView image = view_of(gray);
  if (query.reach_px < 1) return {};
  const Eigen::Vector2d along = query.b - query.a;
  const double length = along.norm();
  if (length < 2) return {};
  const Eigen::Vector2d outward = Eigen::Vector2d(along.y(), -along.x()) / length;
  const SideFrame frame{query.a, along, query.dark_inside ? outward : Eigen::Vector2d(-outward)};
  const int count = profile_count(length);

  thread_local SideBuffers buffers;
  sample_profiles(image, frame, count, query.reach_px, buffers);
  const int min_profiles = std::max(3, static_cast<int>(kMinProfileFraction * count));
  if (static_cast<int>(buffers.profiles.size()) < min_profiles) return {};
  const std::optional<SideEdge> edge = side_edge(buffers, query.reach_px);
  if (!edge) return {};
  EdgePoints points(image, query, frame, *edge, buffers);
  points.measure();
  MeasuredSide side{fit_side_line(buffers, min_profiles), points.estimator() == Estimator::kPeak};
  // A final pass's short window can place a side up to a pixel from where the first pass's long
  // profiles put it: beyond a margin of paper narrower than a cell (a tag near the edge of a box
  // face, bench/markers' cubes) the next face pulls the long profiles. When the profiles agree on
  // such a line, the side is measured once more about it.
  if (!side.line && query.may_recentre && query.max_offset_px <= kFinalPassOffsetPx &&
      static_cast<int>(buffers.far_offsets.size()) >= min_profiles) {
    const double shift_px = upper_median(buffers.far_offsets, buffers.sorted);
    if (std::abs(shift_px) <= kMaxRecentrePx) {
      SideQuery shifted = query;
      shifted.a += shift_px * frame.to_light;
      shifted.b += shift_px * frame.to_light;
      shifted.may_recentre = false;
      return measure_side(gray, shifted);
    }
  }
  return side;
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
    const Line2 side_line = Line2::through(a, b);
    const double depth_px = 0.5 * (std::abs(side_line.signed_distance(quad[(k + 2) % 4])) +
                                   std::abs(side_line.signed_distance(quad[(k + 3) % 4])));
    const double cell_px = depth_px / border_cells;
    const int reach_px = std::min(5, static_cast<int>(0.75 * cell_px));
    SideQuery query{a, b, dark_inside, std::max(1, reach_px), cell_px, max_offset_px, true, true};
    MeasuredSide side = measure_side(gray, query);
    // A blurred side too faint or too thin for the peak estimate may still give the area one.
    if (!side.line && side.blurred) {
      query.allow_peak = false;
      side = measure_side(gray, query);
    }
    if (!side.line) return std::nullopt;
    lines[static_cast<std::size_t>(k)] = *side.line;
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

bool within_shift(const Quad& refined, const Quad& quad, double max_shift_px) {
  for (std::size_t k = 0; k < 4; ++k) {
    if ((refined[k] - quad[k]).norm() > max_shift_px) return false;
  }
  return signed_area2(refined) > 0;
}

std::optional<Quad> locate_quad(const cv::Mat& gray, const Quad& quad, bool dark_inside,
                                int border_cells, double max_shift_px) {
  return refine_once(gray, quad, dark_inside, border_cells, max_shift_px);
}

std::optional<Quad> finish_quad(const cv::Mat& gray, const Quad& located, const Quad& quad,
                                bool dark_inside, int border_cells, double max_shift_px) {
  const std::optional<Quad> refined =
      refine_once(gray, located, dark_inside, border_cells, kFinalPassOffsetPx);
  if (!refined || !within_shift(*refined, quad, max_shift_px)) return std::nullopt;
  return refined;
}

std::optional<Quad> refine_quad(const cv::Mat& gray, const Quad& quad, bool dark_inside,
                                int border_cells, double max_shift_px) {
  const std::optional<Quad> located =
      locate_quad(gray, quad, dark_inside, border_cells, max_shift_px);
  if (!located) return std::nullopt;
  return finish_quad(gray, *located, quad, dark_inside, border_cells, max_shift_px);
}

}  // namespace waymark::internal
