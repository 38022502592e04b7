#pragma once
// Cutting a dark blob at its necks. Where the paper round a marker is a pixel or two wide (a tag
// printed on a cube's face, the face's edge a fraction of a cell beyond its border) and a darker
// face, a shadow or another marker lies right beyond it, the dark mask (threshold.h) takes the
// paper for the slope down to the dark on either side, and the border and what lies beyond make
// one blob that is no quad. The paper is still a light ridge in the image, and where the mask
// does keep it light the two often touch only at a corner.

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include <waymark/detect/internal/blob_segmentation.h>

namespace waymark::internal {

// The pixels of `blob` (a set component of `mask`, the dark mask of `gray`) less those on a light
// ridge of `gray` (a pixel brighter by 15 % of its 13 x 13 neighbourhood's grey range than both
// pixels 2 px away on either side along its row, or along its column) and less those whose only
// link to a set pixel of the next row is diagonal: a CV_8UC1 mask of the blob's box with a 1 px
// unset frame round it, 255 where set, whose pixel (0, 0) is `mask`'s pixel `origin` (set here).
// Other blobs' pixels inside the box are left out.
cv::Mat cut_blob_at_necks(const cv::Mat& gray, const cv::Mat& mask, const Blob& blob,
                          cv::Point& origin);

}  // namespace waymark::internal
