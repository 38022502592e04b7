#pragma once
// Local thresholding: which pixels are dark relative to their neighbourhood.

#include <opencv2/core/mat.hpp>

namespace waymark::internal {

// Side of the square tiles whose grey range sets the local threshold, px.
constexpr int kThresholdTilePx = 4;

// A CV_8UC1 mask, 255 where a pixel is dark relative to its neighbourhood (its 4x4 tile and the 8
// tiles around it, 12 x 12 px), 0 elsewhere. Where that neighbourhood's grey range is below
// `min_contrast_grey` (flat paper, a flat dark area, faint texture) the pixel is 0: no edge can be
// there, so flat regions give no contours and cost nothing downstream. Large dark areas thus
// become rings along their edges, whose outer and inner boundaries still follow the true edges.
//
// Within the range [lo, hi], a pixel in the lower 38 % is dark and one in the upper half is not.
// One in between is dark only where it lies on a slope down to something darker or at the bottom
// of a narrow valley (a pixel 2 px away along a row or column darker by 15 % of the range, or
// both pixels 2 px away on either side brighter by that much): a blurred edge or a thin blurred
// line. A flat area in between is not dark: that is paper in a shadow seen next to lit paper and
// ink. Without this rule the shadowed side of a shadow edge is dark for about a neighbourhood's
// width all along the edge, and where the edge crosses a marker that strip joins the black
// border to the clutter beyond the quiet zone, so the border is no longer a quad. The middle of
// the range stays the threshold at every edge, whatever the light falling on it.
cv::Mat dark_mask(const cv::Mat& gray, int min_contrast_grey);

}  // namespace waymark::internal
