#pragma once
// Local thresholding: which pixels are dark relative to their neighbourhood.

#include <opencv2/core/mat.hpp>

namespace waymark::internal {

// Side of the square tiles whose grey range sets the local threshold, px.
constexpr int kThresholdTilePx = 4;

// A CV_8UC1 mask, 255 where a pixel is darker than the middle of the grey range of its
// neighbourhood (its 4x4 tile and the 8 tiles around it, 12 x 12 px), 0 elsewhere. Where that range
// is below `min_contrast_grey` (flat paper, a flat dark area, faint texture) the pixel is 0: no
// edge can be there, so flat regions give no contours and cost nothing downstream. Large dark
// areas thus become rings along their edges, whose outer and inner boundaries still follow the
// true edges. The local range (not a mean) keeps the threshold in the middle of the step at every
// edge, whatever the light falling on it.
cv::Mat dark_mask(const cv::Mat& gray, int min_contrast_grey);

}  // namespace waymark::internal
