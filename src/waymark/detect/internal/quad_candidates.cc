#include <waymark/detect/internal/quad_candidates.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>

#include <opencv2/imgproc.hpp>

#include <waymark/detect/internal/blob_segmentation.h>
#include <waymark/detect/internal/threshold.h>

namespace waymark::internal {
namespace {

// A blob's area over its convex hull's: a square is 1; an occluder biting a tenth of the border
// leaves well above this, while rings, letters and clutter fall below.
constexpr double kMinSolidity = 0.8;

// Twice the area enclosed by a closed polygon (non-negative).
std::int64_t area2(std::span<const cv::Point> polygon) {
  std::int64_t sum = 0;
  cv::Point previous = polygon.back();
  for (const cv::Point& p : polygon) {
    sum +=
        static_cast<std::int64_t>(previous.x) * p.y - static_cast<std::int64_t>(previous.y) * p.x;
    previous = p;
  }
  return sum < 0 ? -sum : sum;
}

// Twice the area of the octagon through the boundary's extreme points along x, y and the two
// diagonals. They lie on the convex hull in this order, so this is at most twice the hull's area:
// enough to reject most ragged blobs without computing the hull.
std::int64_t extreme_octagon_area2(std::span<const cv::Point> boundary) {
  // Per direction (E, SE, S, SW, W, NW, N, NE on screen) the point maximising it.
  static constexpr int kDx[8] = {1, 1, 0, -1, -1, -1, 0, 1};
  static constexpr int kDy[8] = {0, 1, 1, 1, 0, -1, -1, -1};
  std::array<cv::Point, 8> extreme;
  std::array<int, 8> best;
  best.fill(std::numeric_limits<int>::min());
  for (const cv::Point& p : boundary) {
    for (int d = 0; d < 8; ++d) {
      const int value = kDx[d] * p.x + kDy[d] * p.y;
      if (value > best[d]) {
        best[d] = value;
        extreme[d] = p;
      }
    }
  }
  return area2(extreme);
}

}  // namespace

std::vector<QuadCandidate> find_quad_candidates(const cv::Mat& gray, const QuadSearch& search) {
  const cv::Mat mask = dark_mask(gray, search.min_contrast_grey);
  const BlobSegmentation segmentation(mask, search.want_dark_inside, search.want_light_inside);

  const double scale = search.decimation;
  const double min_side = search.min_side_px / scale;
  const double max_perimeter = 2.0 * (gray.cols + gray.rows);
  std::vector<QuadCandidate> candidates;
  std::vector<cv::Point> contour;
  std::vector<int> hull;
  std::vector<cv::Point> hull_points;
  for (const Blob& blob : segmentation.blobs()) {
    const bool is_outer = !blob.is_hole;
    // The boundary's box: a dark blob's own; a hole's border runs on the dark pixels around it.
    const int margin = is_outer ? 0 : 1;
    const int box_width = blob.max_x - blob.min_x + 1 + 2 * margin;
    const int box_height = blob.max_y - blob.min_y + 1 + 2 * margin;
    if (box_width < min_side - 1 || box_height < min_side - 1) continue;
    const double box_area = static_cast<double>(box_width) * box_height;
    if (is_outer) {
      // Bounds from the labelling reject most clutter before its boundary is traced, and never a
      // blob the tests below keep: the boundary's area as measured below is the area inside it
      // less one pixel (0.5 for an isolated pixel), so at most row_span_pixels - 0.5; its hull's
      // is at least the extreme points' hexagon's; its length at least twice the longer box side
      // less 2 (there and back).
      const double max_area = blob.row_span_pixels - 0.5;
      if (max_area < 0.25 * box_area) continue;
      const double min_perimeter = 2.0 * (std::max(box_width, box_height) - 1);
      const double hexagon_area = 0.5 * static_cast<double>(area2(blob.extreme_points));
      if (max_area < kMinSolidity * (hexagon_area + 0.5 * min_perimeter)) continue;
    }
    segmentation.trace_boundary(blob, contour);
    const double perimeter = static_cast<double>(contour.size());
    if (perimeter < 4 * min_side - 4 || perimeter > max_perimeter) continue;
    // The traced boundary runs along pixel centres, so its area misses about half a pixel all
    // round; add it back before comparing with the hull.
    const double area = 0.5 * static_cast<double>(area2(contour)) + 0.5 * perimeter;
    if (area < 0.25 * box_area) continue;
    const double octagon_area = 0.5 * static_cast<double>(extreme_octagon_area2(contour));
    if (area < kMinSolidity * (octagon_area + 0.5 * perimeter)) continue;
    cv::convexHull(contour, hull, false, false);
    hull_points.clear();
    for (int i : hull) hull_points.push_back(contour[static_cast<std::size_t>(i)]);
    const double hull_area = 0.5 * static_cast<double>(area2(hull_points)) + 0.5 * perimeter;
    if (area < kMinSolidity * hull_area) continue;

    std::optional<Quad> quad = fit_quad(contour, hull, std::max(2.0, min_side - 1));
    if (!quad) continue;
    QuadCandidate candidate;
    candidate.dark_inside = is_outer;
    // The boundary pixels are the dark ones: the edge lies half a pixel further toward the light
    // side (outward for a dark square, inward for a light hole).
    const Eigen::Vector2d centre = 0.25 * ((*quad)[0] + (*quad)[1] + (*quad)[2] + (*quad)[3]);
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector2d away = ((*quad)[k] - centre).normalized();
      // Moving each side by 0.5 px moves a corner of a right angle by 0.5 * sqrt(2) px.
      const Eigen::Vector2d shifted =
          (*quad)[k] + (is_outer ? 1.0 : -1.0) * 0.5 * std::sqrt(2.0) * away;
      candidate.corners_px[k] =
          (shifted + Eigen::Vector2d(0.5, 0.5)) * scale - Eigen::Vector2d(0.5, 0.5);
    }
    candidates.push_back(candidate);
  }
  return candidates;
}

}  // namespace waymark::internal
