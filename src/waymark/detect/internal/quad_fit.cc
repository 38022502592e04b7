#include <waymark/detect/internal/quad_fit.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

#include <waymark/core/plane_geometry.h>
#include <waymark/detect/internal/line_fit.h>

namespace waymark::internal {
namespace {

// The most hull vertices searched exhaustively for the largest inscribed quad.
constexpr int kMaxHullVertices = 14;
// Points within this distance of a side's line support it, px.
constexpr double kInlierDistancePx = 1.0;
// A side's line must be supported by this fraction of its run (the rest may be occluder).
constexpr double kMinInlierFraction = 0.4;
// A side's line is the one with the most support unless another's points score this much more
// by closeness (robust_side_line), on runs of at least kMinCloserRunPoints points: on shorter ones
// the pixel grid alone spreads the points over the inlier band and closeness says little (from 20
// points it turned a letter and a stroke of 10-30 px of the natural images into markers).
constexpr double kCloserScoreRatio = 1.05;
constexpr int kMinCloserRunPoints = 32;

Eigen::Vector2d to_vec(const cv::Point& p) { return Eigen::Vector2d(p.x, p.y); }

// fit_quad()'s buffers, one set per thread, kept between calls: the search calls it for every
// blob, and a dozen small vectors allocated afresh each time cost a sixth of the fit.
struct QuadFitBuffers {
  std::vector<cv::Point> hull_points;
  std::vector<cv::Point> simplified;
  std::vector<int> kept;
  std::vector<Eigen::Vector2d> run;
  std::vector<Eigen::Vector2d> inliers;
};

QuadFitBuffers& buffers() {
  thread_local QuadFitBuffers buffers;
  return buffers;
}

// Indices (into the contour) of the four hull vertices spanning the largest quad, in contour
// order.
std::optional<std::array<int, 4>> largest_inscribed_quad(std::span<const cv::Point> contour,
                                                         std::span<const int> hull,
                                                         double min_side_px) {
  if (hull.size() < 4) return std::nullopt;
  // A ragged or rounded boundary has many hull vertices; simplifying the hull keeps the corners.
  std::vector<cv::Point>& hull_points = buffers().hull_points;
  hull_points.clear();
  for (int i : hull) hull_points.push_back(contour[static_cast<std::size_t>(i)]);
  double epsilon = std::max(0.5, 0.02 * min_side_px);
  std::vector<cv::Point>& simplified = buffers().simplified;
  std::vector<int>& kept = buffers().kept;
  kept.clear();
  for (int attempt = 0; attempt < 6; ++attempt) {
    simplified.clear();
    cv::approxPolyDP(hull_points, simplified, epsilon, true);
    if (static_cast<int>(simplified.size()) <= kMaxHullVertices) break;
    epsilon *= 2;
  }
  if (simplified.size() < 4 || static_cast<int>(simplified.size()) > kMaxHullVertices) {
    return std::nullopt;
  }
  // Map the simplified vertices back to contour indices (approxPolyDP keeps original points).
  for (const cv::Point& p : simplified) {
    for (std::size_t h = 0; h < hull_points.size(); ++h) {
      if (hull_points[h] == p) {
        kept.push_back(hull[h]);
        break;
      }
    }
  }
  if (kept.size() != simplified.size()) return std::nullopt;
  std::sort(kept.begin(), kept.end());
  const int n = static_cast<int>(kept.size());
  double best_area = -1;
  std::array<int, 4> best{};
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      for (int c = b + 1; c < n; ++c) {
        for (int d = c + 1; d < n; ++d) {
          const Eigen::Vector2d pa = to_vec(contour[static_cast<std::size_t>(kept[a])]);
          const Eigen::Vector2d pb = to_vec(contour[static_cast<std::size_t>(kept[b])]);
          const Eigen::Vector2d pc = to_vec(contour[static_cast<std::size_t>(kept[c])]);
          const Eigen::Vector2d pd = to_vec(contour[static_cast<std::size_t>(kept[d])]);
          const double area = std::abs(cross2(pc - pa, pd - pb));
          if (area > best_area) {
            best_area = area;
            best = {kept[a], kept[b], kept[c], kept[d]};
          }
        }
      }
    }
  }
  return best;
}

// The line of one side from the contour points of its run, ignoring points off the side.
std::optional<Line2> robust_side_line(const std::vector<Eigen::Vector2d>& run) {
  const int n = static_cast<int>(run.size());
  if (n < 4) return std::nullopt;
  // Deterministic candidates: lines through pairs of points at fixed fractions of the run, so a
  // bitten third of the run at either end or in the middle still leaves one clean pair.
  static constexpr double kFractions[][2] = {{0.15, 0.85}, {0.05, 0.5}, {0.5, 0.95}, {0.3, 0.7},
                                             {0.05, 0.3},  {0.7, 0.95}, {0.2, 0.45}, {0.55, 0.8}};
  // The line with the most points within reach, unless another has points clearly closer to it
  // (each point within reach scoring 1 - (d / kInlierDistancePx)^2): a line slanting from the
  // side onto an occluder's edge can be within reach of as many points as the side's own line,
  // but close to few of them. Between lines that both follow the side, the count decides.
  int best_support = -1;
  double best_support_score = 0;
  Line2 best_line;
  int closest_support = -1;
  double closest_score = -1;
  Line2 closest_line;
  for (const auto& f : kFractions) {
    const Eigen::Vector2d& a = run[static_cast<std::size_t>(f[0] * (n - 1))];
    const Eigen::Vector2d& b = run[static_cast<std::size_t>(f[1] * (n - 1))];
    if ((b - a).squaredNorm() < 4.0) continue;
    const Line2 line = Line2::through(a, b);
    int support = 0;
    double score = 0;
    for (const Eigen::Vector2d& p : run) {
      const double d = std::abs(line.signed_distance(p)) / kInlierDistancePx;
      if (d <= 1) {
        ++support;
        score += 1 - d * d;
      }
    }
    if (support > best_support) {
      best_support = support;
      best_support_score = score;
      best_line = line;
    }
    if (score > closest_score) {
      closest_score = score;
      closest_support = support;
      closest_line = line;
    }
    // A line within reach of every point has the most support, and one scoring n / ratio or more
    // cannot be beaten by closeness either (no line scores more than n): the lines left cannot
    // change the choice. Most sides of most blobs are clean, and stop at the first line.
    if (support == n && (n < kMinCloserRunPoints || kCloserScoreRatio * score >= n)) break;
  }
  if (n >= kMinCloserRunPoints && closest_score > kCloserScoreRatio * best_support_score) {
    best_support = closest_support;
    best_line = closest_line;
  }
  if (best_support < std::max(3, static_cast<int>(kMinInlierFraction * n))) return std::nullopt;
  Line2 line = best_line;
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<Eigen::Vector2d>& inliers = buffers().inliers;
    inliers.clear();
    for (const Eigen::Vector2d& p : run) {
      if (std::abs(line.signed_distance(p)) <= kInlierDistancePx) inliers.push_back(p);
    }
    const std::optional<Line2> refit = fit_line(inliers);
    if (!refit) return std::nullopt;
    line = *refit;
  }
  return line;
}

}  // namespace

double signed_area2(const Quad& quad) { return 2 * signed_polygon_area(quad); }

std::optional<Quad> fit_quad(std::span<const cv::Point> contour, std::span<const int> hull,
                             double min_side_px) {
  const std::optional<std::array<int, 4>> corners =
      largest_inscribed_quad(contour, hull, min_side_px);
  if (!corners) return std::nullopt;
  const int n = static_cast<int>(contour.size());
  std::array<Line2, 4> lines;
  for (int k = 0; k < 4; ++k) {
    const int begin = (*corners)[k];
    const int end = k == 3 ? (*corners)[0] + n : (*corners)[k + 1];
    std::vector<Eigen::Vector2d>& run = buffers().run;
    run.clear();
    for (int i = begin; i <= end; ++i)
      run.push_back(to_vec(contour[static_cast<std::size_t>(i % n)]));
    const std::optional<Line2> line = robust_side_line(run);
    if (!line) return std::nullopt;
    lines[static_cast<std::size_t>(k)] = *line;
  }
  Quad quad;
  for (int k = 0; k < 4; ++k) {
    const std::optional<Eigen::Vector2d> corner = intersect(lines[(k + 3) % 4], lines[k]);
    if (!corner) return std::nullopt;
    quad[static_cast<std::size_t>(k)] = *corner;
  }
  // Intersections far from the boundary's own corners mean nearly parallel neighbours (a sliver,
  // not a quad); a corner hidden by an occluder still lies within a fraction of a side.
  const double max_corner_shift = std::max(3.0, 0.35 * n / 4.0);
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d seen = to_vec(contour[static_cast<std::size_t>((*corners)[k])]);
    if ((quad[k] - seen).norm() > max_corner_shift) return std::nullopt;
  }
  if (signed_area2(quad) < 0) std::swap(quad[1], quad[3]);
  // Convex, and no side shorter than allowed.
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d& a = quad[k];
    const Eigen::Vector2d& b = quad[(k + 1) % 4];
    const Eigen::Vector2d& c = quad[(k + 2) % 4];
    if ((b - a).norm() < min_side_px) return std::nullopt;
    if (cross2(b - a, c - b) <= 0) return std::nullopt;
  }
  return quad;
}

}  // namespace waymark::internal
