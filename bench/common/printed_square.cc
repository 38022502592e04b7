// The printed square from a detector's border square, through the homography of the marker
// plane (exact for a pinhole, and the peers' own model of a tag).

#include <optional>

#include <Eigen/Core>

#include <waymark/core/homography.h>

#include <waymark/markers/family.h>
#include <waymark/markers/marker_geometry.h>

#include "marker_method.h"

namespace waymark::bench {

Quad printed_square_from_border(const std::string& family_name, const Quad& border_px) {
  const MarkerFamily& family = marker_family(family_name);
  if (family.border_polarity() == BorderPolarity::kBlackInside) return border_px;
  const std::array<Eigen::Vector3d, 4> border = border_corners_in_marker(family, 1.0);
  const std::array<Eigen::Vector3d, 4> printed = marker_corners_in_marker(1.0);
  // The marker plane (x, y) to the image, from the four border corners.
  const std::optional<Homography> image_from_marker = Homography::from_points(
      {border[0].head<2>(), border[1].head<2>(), border[2].head<2>(), border[3].head<2>()},
      border_px);
  if (!image_from_marker) return border_px;  // a degenerate quad is scored as it is
  Quad out;
  for (int i = 0; i < 4; ++i) out[i] = image_from_marker->map(printed[i].head<2>());
  return out;
}

}  // namespace waymark::bench
