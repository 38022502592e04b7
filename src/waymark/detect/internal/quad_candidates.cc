#include <waymark/detect/internal/quad_candidates.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <span>

#include <opencv2/imgproc.hpp>

#include <waymark/detect/internal/blob_necks.h>
#include <waymark/detect/internal/blob_segmentation.h>
#include <waymark/detect/internal/contour_hull.h>
#include <waymark/detect/internal/threshold.h>

namespace waymark::internal {
namespace {

// A blob's area over its convex hull's: a square is 1; an occluder biting a tenth of the border
// leaves well above this, while rings, letters and clutter fall below.
constexpr double kMinSolidity = 0.8;
// Only blobs whose box is at least this many searched px each way are bridged (bridge_ring_gap):
// most clutter is smaller, and a marker much smaller has cells too thin to be read with its ring
// cut.
constexpr int kMinBridgedBoxPx = 24;
// A cut ring's boundary still encloses the ring's own dark pixels (and the data cells joined to
// it): at least this fraction of its outline's area (an 8-cell ring alone is 0.44).
constexpr double kMinCutRingSolidity = 0.4;
// Only dark blobs whose box is at least this many searched px each way are cut at their necks
// (blob_necks.h) when they give no quad: most clutter is smaller, and cutting costs a pass over
// the blob's box.
constexpr int kMinCutBoxPx = 20;
// Nor are blobs whose box is larger than this either way, searched px, or whose pixels fill less
// than kMinCutFill of it: a dark face or shadow joined to a few borders is no larger, and the dark
// regions of a textured background that span the image are sparse.
constexpr int kMaxCutBoxPx = 320;
constexpr double kMinCutFill = 0.2;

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

// Directions E, SE, S, SW, W, NW, N, NE on screen.
constexpr int kDx[8] = {1, 1, 0, -1, -1, -1, 0, 1};
constexpr int kDy[8] = {0, 1, 1, 1, 0, -1, -1, -1};

// Twice the area of the octagon through the boundary's extreme points along x, y and the two
// diagonals. They lie on the convex hull in this order, so this is at most twice the hull's area:
// enough to reject most ragged blobs without computing the hull. `outline` gets the boundary's
// outline: per direction both ends of the points maximising it (a side along that direction has
// many), clockwise on screen; it lies on the hull, and for a quad it is the quad, however turned.
std::int64_t extreme_octagon_area2(std::span<const cv::Point> boundary,
                                   std::array<cv::Point, 16>& outline) {
  // Per direction the first point maximising it, and the ends of those that do.
  std::array<cv::Point, 8> extreme;
  std::array<int, 8> best;
  std::array<int, 8> first_along{};
  std::array<int, 8> last_along{};
  best.fill(std::numeric_limits<int>::min());
  for (const cv::Point& p : boundary) {
    for (int d = 0; d < 8; ++d) {
      const int value = kDx[d] * p.x + kDy[d] * p.y;
      if (value < best[d]) continue;
      // Along the tie, clockwise on screen: (-dy, dx).
      const int along = -kDy[d] * p.x + kDx[d] * p.y;
      const std::size_t k = static_cast<std::size_t>(2 * d);
      if (value > best[d]) {
        best[d] = value;
        extreme[d] = p;
        first_along[d] = last_along[d] = along;
        outline[k] = outline[k + 1] = p;
      } else if (along < first_along[d]) {
        first_along[d] = along;
        outline[k] = p;
      } else if (along > last_along[d]) {
        last_along[d] = along;
        outline[k + 1] = p;
      }
    }
  }
  return area2(extreme);
}

// The edges of a closed polygon (repeated vertices skipped), for distance tests.
class Outline {
 public:
  explicit Outline(std::span<const cv::Point> polygon) {
    cv::Point previous = polygon.back();
    for (const cv::Point& q : polygon) {
      if (q == previous) continue;
      const cv::Point2d d = q - previous;
      edges_[count_++] = Edge{cv::Point2d(previous), d, 1.0 / d.dot(d)};
      length_ += std::sqrt(d.dot(d));
      previous = q;
    }
  }
  double length() const { return length_; }
  // The squared distance from p to the outline, or any value up to max_distance2 once p is found
  // within that; `hint` (updated) is the edge tried first, the one the previous point of a
  // boundary was near.
  double distance2(const cv::Point& p, double max_distance2, int& hint) const {
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < count_; ++i) {
      const int e = (hint + i) % count_;
      const Edge& edge = edges_[static_cast<std::size_t>(e)];
      const cv::Point2d to_p = cv::Point2d(p) - edge.origin;
      const double t = std::clamp(to_p.dot(edge.direction) * edge.inverse_length2, 0.0, 1.0);
      const cv::Point2d off = to_p - t * edge.direction;
      const double d2 = off.dot(off);
      if (d2 <= max_distance2) {
        hint = e;
        return d2;
      }
      best = std::min(best, d2);
    }
    return best;
  }
  bool empty() const { return count_ == 0; }

 private:
  struct Edge {
    cv::Point2d origin;
    cv::Point2d direction;
    double inverse_length2 = 0;
  };
  std::array<Edge, 16> edges_;
  int count_ = 0;
  double length_ = 0;
};

// A light occluder over part of a classic border cuts its black ring: the boundary then runs in
// through the gap and round the inside, and encloses only the dark pixels, far too little for the
// solidity test. The boundary's points on its outline (extreme_octagon_area2) with that one detour
// replaced by its chord across the gap enclose the square again. `bridged` gets them when the
// boundary leaves its outline in one place only (detours of fewer than kMinDetourPoints points are
// noise and nicks) and the chord is at most kMaxGapFraction of the outline's length; false
// otherwise. Letters, grids and other clutter leave their outline in several places, or far, or
// enclose little even bridged.
constexpr double kOutlineDistancePx = 2.0;
constexpr std::size_t kMinDetourPoints = 3;
constexpr double kMaxGapFraction = 0.125;

bool bridge_ring_gap(std::span<const cv::Point> contour, std::span<const cv::Point> outline_points,
                     std::vector<cv::Point>& bridged) {
  const Outline outline(outline_points);
  if (outline.empty()) return false;
  const double max_distance2 = kOutlineDistancePx * kOutlineDistancePx;
  const double max_gap2 = std::pow(kMaxGapFraction * outline.length(), 2);
  // The boundary starts at its first pixel in raster order, an extreme point on the outline.
  int hint = 0;
  if (outline.distance2(contour.front(), max_distance2, hint) > max_distance2) return false;
  bridged.clear();
  int detours = 0;
  std::size_t off_run = 0;
  cv::Point last_on = contour.front();
  for (std::size_t i = 0; i < contour.size(); ++i) {
    const cv::Point& p = contour[i];
    const double d2 = outline.distance2(p, max_distance2, hint);
    if (d2 > max_distance2) {
      // Boundary points are at most sqrt(2) px apart: the next ones stay off the outline until
      // they can have covered the distance.
      const std::size_t skip =
          static_cast<std::size_t>((std::sqrt(d2) - kOutlineDistancePx) / std::numbers::sqrt2);
      const std::size_t next = std::min(contour.size(), i + 1 + skip);
      off_run += next - i;
      i = next - 1;
      continue;
    }
    if (off_run >= kMinDetourPoints) {
      const cv::Point2d gap = p - last_on;
      if (++detours > 1 || gap.dot(gap) > max_gap2) return false;
    }
    off_run = 0;
    last_on = p;
    bridged.push_back(p);
  }
  // A detour running on to the end closes at the first point.
  if (off_run >= kMinDetourPoints) {
    const cv::Point2d gap = contour.front() - last_on;
    if (++detours > 1 || gap.dot(gap) > max_gap2) return false;
  }
  return detours == 1;
}

// The quad of one blob's boundary, on the boundary pixels' centres, if it passes the tests of
// find_quad_candidates(); `contour`, `bridged`, `hull` and `hull_points` are scratch.
struct BlobQuad {
  Quad corners;
  bool gap_bridged = false;
};

std::optional<BlobQuad> blob_quad(const BlobSegmentation& segmentation, const Blob& blob,
                                  double min_side, std::size_t max_perimeter,
                                  std::vector<cv::Point>& contour, std::vector<cv::Point>& bridged,
                                  std::vector<int>& hull, std::vector<cv::Point>& hull_points) {
  const bool is_outer = !blob.is_hole;
  // The boundary's box: a dark blob's own; a hole's border runs on the dark pixels around it.
  const int margin = is_outer ? 0 : 1;
  const int box_width = blob.max_x - blob.min_x + 1 + 2 * margin;
  const int box_height = blob.max_y - blob.min_y + 1 + 2 * margin;
  const double box_area = static_cast<double>(box_width) * box_height;
  if (is_outer) {
    // Bounds from the labelling reject most clutter before its boundary is traced, and never a
    // blob the tests below keep: the boundary's area as measured below is the area inside it
    // less one pixel (0.5 for an isolated pixel), so at most row_span_pixels - 0.5; its hull's
    // is at least the extreme points' hexagon's; its length at least twice the longer box side
    // less 2 (there and back).
    const double max_area = blob.row_span_pixels - 0.5;
    if (max_area < 0.25 * box_area) return std::nullopt;
    const double min_perimeter = 2.0 * (std::max(box_width, box_height) - 1);
    const double hexagon_area = 0.5 * static_cast<double>(area2(blob.extreme_points));
    if (max_area < kMinSolidity * (hexagon_area + 0.5 * min_perimeter)) return std::nullopt;
  }
  // A boundary longer than any the tests below keep is not followed round.
  segmentation.trace_boundary(blob, contour, max_perimeter);
  double perimeter = static_cast<double>(contour.size());
  if (perimeter < 4 * min_side - 4 || contour.size() > max_perimeter) return std::nullopt;
  // The traced boundary runs along pixel centres, so its area misses about half a pixel all
  // round; add it back before comparing with the hull.
  double area = 0.5 * static_cast<double>(area2(contour)) + 0.5 * perimeter;
  if (area < 0.25 * box_area && !is_outer) return std::nullopt;
  std::array<cv::Point, 16> outline;
  const double octagon_area = 0.5 * static_cast<double>(extreme_octagon_area2(contour, outline));
  bool gap_bridged = false;
  if (area < 0.25 * box_area || area < kMinSolidity * (octagon_area + 0.5 * perimeter)) {
    if (!is_outer || std::min(box_width, box_height) < kMinBridgedBoxPx ||
        area < kMinCutRingSolidity * (octagon_area + 0.5 * perimeter) ||
        !bridge_ring_gap(contour, outline, bridged)) {
      return std::nullopt;
    }
    contour.swap(bridged);
    gap_bridged = true;
    perimeter = static_cast<double>(contour.size());
    area = 0.5 * static_cast<double>(area2(contour)) + 0.5 * perimeter;
    if (area < kMinSolidity * (octagon_area + 0.5 * perimeter)) return std::nullopt;
  }
  contour_hull(contour, hull);
  hull_points.clear();
  for (int i : hull) hull_points.push_back(contour[static_cast<std::size_t>(i)]);
  const double hull_area = 0.5 * static_cast<double>(area2(hull_points)) + 0.5 * perimeter;
  if (area < kMinSolidity * hull_area) return std::nullopt;

  std::optional<Quad> quad = fit_quad(contour, hull, std::max(2.0, min_side - 1));
  // A gap at a corner may leave the boundary solid enough with its detour through the inside,
  // yet too long beside a side's own points for that side's line: the bridged boundary has none.
  if (!quad && is_outer && !gap_bridged && std::min(box_width, box_height) >= kMinBridgedBoxPx &&
      bridge_ring_gap(contour, outline, bridged)) {
    contour_hull(bridged, hull);
    quad = fit_quad(bridged, hull, std::max(2.0, min_side - 1));
    gap_bridged = true;
  }
  if (!quad) return std::nullopt;
  return BlobQuad{*quad, gap_bridged};
}

// Where the quads of one mask of the searched image go, and how the mask's pixels map to its.
struct MaskPlacement {
  cv::Point origin;  // the searched image's pixel at the mask's (0, 0)
  // Whether a dark blob of marker size that gives no quad is cut at its necks (blob_necks.h) and
  // its pieces tried again.
  bool cut_necks = false;
};

void append_quads(const cv::Mat& gray, const cv::Mat& mask, const QuadSearch& search,
                  const MaskPlacement& placement, std::vector<QuadCandidate>& candidates);

// A dark blob of marker size that gave no quad may be a border joined through a narrow margin to
// what lies beyond it (blob_necks.h): its pieces once cut at its necks are tried once more.
void append_quads_of_cut_blob(const cv::Mat& gray, const cv::Mat& mask, const Blob& blob,
                              const QuadSearch& search, const MaskPlacement& placement,
                              std::vector<QuadCandidate>& candidates) {
  MaskPlacement pieces;
  const cv::Mat cut = cut_blob_at_necks(gray, mask, blob, pieces.origin);
  pieces.origin += placement.origin;
  QuadSearch dark_only = search;
  dark_only.want_light_inside = false;
  append_quads(gray, cut, dark_only, pieces, candidates);
}

// The quads of the dark blobs of `mask` (and of its holes if the search wants them), placed in
// the searched image `gray`, appended to `candidates`.
void append_quads(const cv::Mat& gray, const cv::Mat& mask, const QuadSearch& search,
                  const MaskPlacement& placement, std::vector<QuadCandidate>& candidates) {
  const BlobSegmentation segmentation(mask, search.want_dark_inside, search.want_light_inside);
  const double scale = search.decimation;
  const double min_side = search.min_side_px / scale;
  const std::size_t max_perimeter = 2 * static_cast<std::size_t>(mask.cols + mask.rows);
  std::vector<cv::Point> contour;
  std::vector<cv::Point> bridged;
  std::vector<int> hull;
  std::vector<cv::Point> hull_points;
  for (const Blob& blob : segmentation.blobs()) {
    const bool is_outer = !blob.is_hole;
    const int margin = is_outer ? 0 : 1;
    const int box_width = blob.max_x - blob.min_x + 1 + 2 * margin;
    const int box_height = blob.max_y - blob.min_y + 1 + 2 * margin;
    if (box_width < min_side - 1 || box_height < min_side - 1) continue;
    const std::optional<BlobQuad> quad =
        blob_quad(segmentation, blob, min_side, max_perimeter, contour, bridged, hull, hull_points);
    if (!quad) {
      if (is_outer && placement.cut_necks && std::min(box_width, box_height) >= kMinCutBoxPx &&
          std::max(box_width, box_height) <= kMaxCutBoxPx &&
          blob.pixel_count >= kMinCutFill * box_width * box_height) {
        append_quads_of_cut_blob(gray, mask, blob, search, placement, candidates);
      }
      continue;
    }
    QuadCandidate candidate;
    candidate.dark_inside = is_outer;
    candidate.gap_bridged = quad->gap_bridged;
    // The boundary pixels are the dark ones: the edge lies half a pixel further toward the light
    // side (outward for a dark square, inward for a light hole).
    const Quad& corners = quad->corners;
    const Eigen::Vector2d centre = 0.25 * (corners[0] + corners[1] + corners[2] + corners[3]);
    const Eigen::Vector2d origin(placement.origin.x, placement.origin.y);
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector2d away = (corners[k] - centre).normalized();
      // Moving each side by 0.5 px moves a corner of a right angle by 0.5 * sqrt(2) px.
      const Eigen::Vector2d shifted =
          corners[k] + (is_outer ? 1.0 : -1.0) * 0.5 * std::sqrt(2.0) * away;
      candidate.corners_px[k] =
          (origin + shifted + Eigen::Vector2d(0.5, 0.5)) * scale - Eigen::Vector2d(0.5, 0.5);
    }
    candidates.push_back(candidate);
  }
}

}  // namespace

std::vector<QuadCandidate> find_quad_candidates(const cv::Mat& gray, const QuadSearch& search) {
  std::vector<QuadCandidate> candidates;
  MaskPlacement whole;
  whole.cut_necks = search.cut_blob_necks;
  append_quads(gray, dark_mask(gray, search.min_contrast_grey), search, whole, candidates);
  return candidates;
}

}  // namespace waymark::internal
