#pragma once
// Reads the grey of every cell of a marker's grid, plus the ring of quiet-zone cells around it,
// through the quad's homography.

#include <optional>
#include <vector>

#include <opencv2/core/mat.hpp>

#include <waymark/core/homography.h>

namespace waymark::internal {

// Greys of the cells x, y in [-1, cells] (grid cells plus the surrounding quiet ring).
class CellGreys {
 public:
  explicit CellGreys(int cells)
      : cells_(cells),
        greys_(static_cast<std::size_t>((cells + 2) * (cells + 2))),
        spreads_(greys_.size()) {}
  int cells() const { return cells_; }
  double at(int x, int y) const { return greys_[index(x, y)]; }
  double& at(int x, int y) { return greys_[index(x, y)]; }
  // Max - min of the cell's samples: large where the "cell" straddles an edge.
  double spread(int x, int y) const { return spreads_[index(x, y)]; }
  double& spread(int x, int y) { return spreads_[index(x, y)]; }

 private:
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>((y + 1) * (cells_ + 2) + (x + 1));
  }
  int cells_;
  std::vector<double> greys_;
  std::vector<double> spreads_;
};

// Each cell's grey is the mean of five bilinear samples (its centre and four points 0.2 cell
// from it), which smooths noise without reaching into neighbouring cells under moderate blur.
// `grid_to_image` maps grid coordinates (cell (x, y) spans [x, x+1] x [y, y+1]) to pixels.
// `quiet_ring`: sample the ring of quiet-zone cells too; without it their greys are left 0 (a
// reversed border's decoder never reads them, and a marker whose quiet zone leaves the image, a
// 41h12 turned 45 degrees near the top edge, is still read). nullopt when a sample falls outside
// the image.
std::optional<CellGreys> sample_cells(const cv::Mat& gray, const Homography& grid_to_image,
                                      int cells, bool quiet_ring);

}  // namespace waymark::internal
