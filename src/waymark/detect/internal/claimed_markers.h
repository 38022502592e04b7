#pragma once
// The markers already read in a frame, as regions no other marker can lie in: the detector reads
// the larger quads first and does not read a smaller quad that lies within a read marker's cells.
// Inside a tag, runs of white data cells and the white ring of a reversed border outline small
// quads that pass the edge refinement and the border check and only fail at the code lookup: on
// ViSP's 640x480 renders of the reversed-border families a third of the reading time went to them.

#include <vector>

#include <Eigen/Core>

#include <waymark/core/homography.h>
#include <waymark/detect/internal/quad_fit.h>
#include <waymark/markers/family.h>

namespace waymark::internal {

class ClaimedMarkers {
 public:
  // A marker read: its family and the homography from its grid (cell (x, y) spans [x, x+1] x
  // [y, y+1], the grid's own orientation, before the code's rotation) to the image.
  void add(const MarkerFamily& family, const Homography& grid_to_image);

  // Whether `quad` lies wholly inside the grid of a marker added, centred on one of its data or
  // white cells. A quad centred on a black cell is left to be read: tagCustom48h12's black centre
  // is where a smaller tag is printed in a recursive layout, and a black cell outlines no quad of a
  // marker of its own otherwise (the border ring is one blob with the rest of the black cells).
  bool covers(const Quad& quad) const;

  bool empty() const { return markers_.empty(); }

 private:
  struct Claimed {
    const MarkerFamily* family = nullptr;
    Eigen::Matrix3d image_to_grid;
    Eigen::Vector2d min_px;  // the grid's bounding box in the image
    Eigen::Vector2d max_px;
  };
  std::vector<Claimed> markers_;
};

}  // namespace waymark::internal
