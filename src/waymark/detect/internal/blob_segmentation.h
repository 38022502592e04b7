#pragma once
// Connected components of a binary mask by run-length labelling, and the boundary of any one of
// them traced on demand. The marker search sees thousands of small blobs of clutter per frame and
// keeps a few dozen: labelling gives every blob's box and size in one pass over the mask, so only
// the few that may be a marker's border pay for their boundary.

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

namespace waymark::internal {

// One component of a mask whose nonzero pixels are "set"; pixels outside the image count as
// unset (as for cv::findContours).
struct Blob {
  // false: an 8-connected component of set pixels. true: a hole, a 4-connected component of unset
  // pixels that does not touch the image border, hence lies inside a set component.
  bool is_hole = false;
  // Bounding box of the component's own pixels (for a hole: its unset pixels), inclusive.
  int min_x = 0;
  int min_y = 0;
  int max_x = 0;
  int max_y = 0;
  int pixel_count = 0;
  // Summed over its rows, the pixels from the row's first pixel to its last, gaps included: at
  // least the area inside its outer boundary (holes included), so a cheap bound on it.
  int row_span_pixels = 0;
  // Six of its pixels on its bounding box, in order around it: the left and right ends of its top
  // row, a rightmost pixel, the right and left ends of its bottom row, a leftmost pixel. Being on
  // the box they are in convex position, so the hexagon they span lies inside the blob's convex
  // hull: a cheap bound on the hull's area.
  std::array<cv::Point, 6> extreme_points;
  // Where its boundary starts: a component's first pixel in raster order; for a hole, the set
  // pixel left of the hole's first pixel.
  cv::Point trace_start;
};

// The blobs of one binary mask, labelled at construction, and their boundaries on demand.
class BlobSegmentation {
 public:
  // Labels the components of `mask` (CV_8UC1, any size >= 1x1, any row stride) that are asked
  // for: set components if `components`, holes if `holes`. trace_boundary() reads the mask's
  // pixels (not copied): they must outlive this and stay unchanged.
  BlobSegmentation(const cv::Mat& mask, bool components, bool holes);

  // In the order cv::findContours(RETR_CCOMP) lists their boundaries, so that callers see the
  // same sequence: the set components by trace_start in reverse raster order (last row first,
  // right to left), each followed by the holes it encloses directly, again in reverse raster
  // order of trace_start.
  const std::vector<Blob>& blobs() const { return blobs_; }

  // The boundary of `blob` (one of blobs()) as cv::findContours with CHAIN_APPROX_NONE gives it:
  // the centres of its border pixels, which are set pixels, closed (the last point neighbours the
  // first) and in the same order from the same first point, trace_start. A component's outer
  // border runs counter-clockwise on screen, a hole's border clockwise; a pixel where the border
  // touches itself (a one-pixel-wide part) comes more than once. Replaces the contents of
  // `boundary`. A border longer than `max_points` is cut short after max_points + 1 points: a
  // caller that would reject it for its length alone need not follow it round (a textured
  // background's dark regions run to thousands of points).
  void trace_boundary(const Blob& blob, std::vector<cv::Point>& boundary,
                      std::size_t max_points = std::numeric_limits<std::size_t>::max()) const;

 private:
  cv::Mat mask_;  // shares the caller's pixels
  std::vector<Blob> blobs_;
};

}  // namespace waymark::internal
