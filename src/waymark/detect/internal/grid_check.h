#pragma once
// A last check of a decoded marker's geometry: the edges between its cells must lie where the
// quad's homography puts them. A corner taken from an occluder's edge distorts the grid near that
// corner, which shows there even when the cells still decode.

#include <cstdint>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include <waymark/core/homography.h>
#include <waymark/detect/internal/cell_decoding.h>
#include <waymark/markers/family.h>

namespace waymark::internal {

// Whether the cell edges of the marker agree with `grid_to_image`. `sampled_code` is the matched
// code as sampled (family.rotate(code(id), rotation)); `levels` the black and white planes of the
// decode. Each cell whose two neighbours along an axis both have the other colour (all three seen
// with their expected colour) gives the grid's local shift along that axis: the mean displacement
// of its two edges, each measured at its midpoint from the area under a normalised profile across
// it (as for the sides); the mean cancels blur, which moves the two edges oppositely. Per quarter
// of the grid the median shift along each axis must stay under max(1 px, 0.1 cell).
bool cell_edges_agree(const cv::Mat& gray, const Homography& grid_to_image,
                      const MarkerFamily& family, std::uint64_t sampled_code,
                      const CellGreys& greys, const GreyLevels& levels);

}  // namespace waymark::internal
