#include <waymark/detect/internal/claimed_markers.h>

#include <cmath>

#include <Eigen/LU>

namespace waymark::internal {

void ClaimedMarkers::add(const MarkerFamily& family, const Homography& grid_to_image) {
  Claimed claimed;
  claimed.family = &family;
  claimed.image_to_grid = grid_to_image.matrix().inverse();
  if (!claimed.image_to_grid.allFinite()) return;
  const Quad corners = grid_to_image.map_square(family.grid_cells());
  claimed.min_px = corners[0];
  claimed.max_px = corners[0];
  for (const Eigen::Vector2d& c : corners) {
    claimed.min_px = claimed.min_px.cwiseMin(c);
    claimed.max_px = claimed.max_px.cwiseMax(c);
  }
  if (!claimed.min_px.allFinite() || !claimed.max_px.allFinite()) return;
  markers_.push_back(claimed);
}

bool ClaimedMarkers::covers(const Quad& quad) const {
  Eigen::Vector2d min_px = quad[0];
  Eigen::Vector2d max_px = quad[0];
  for (const Eigen::Vector2d& c : quad) {
    min_px = min_px.cwiseMin(c);
    max_px = max_px.cwiseMax(c);
  }
  for (const Claimed& claimed : markers_) {
    if ((min_px.array() < claimed.min_px.array()).any() ||
        (max_px.array() > claimed.max_px.array()).any()) {
      continue;
    }
    const double cells = claimed.family->grid_cells();
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    bool inside = true;
    for (const Eigen::Vector2d& c : quad) {
      const Eigen::Vector3d h = claimed.image_to_grid * Eigen::Vector3d(c.x(), c.y(), 1.0);
      const Eigen::Vector2d g = h.head<2>() / h.z();
      if (!(g.x() > 0 && g.y() > 0 && g.x() < cells && g.y() < cells)) {
        inside = false;
        break;
      }
      centre += 0.25 * g;
    }
    if (!inside) continue;
    const MarkerCellKind kind = claimed.family->cell_kind(MarkerCell{
        static_cast<int>(std::floor(centre.x())), static_cast<int>(std::floor(centre.y()))});
    if (kind == MarkerCellKind::kData || kind == MarkerCellKind::kWhite) return true;
  }
  return false;
}

}  // namespace waymark::internal
