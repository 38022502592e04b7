#pragma once
// Turns a quad's sampled cell greys into a marker of one family: checks the border (and quiet
// zone) cells, reads the data bits against a locally fitted threshold and looks the code up.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include <waymark/detect/internal/cell_sampling.h>
#include <waymark/markers/code_lookup.h>
#include <waymark/markers/family.h>

namespace waymark::internal {

struct DecodeLimits {
  // Fraction of the reference cells (fixed black/white cells and quiet ring) allowed to show the
  // wrong colour, as an occluder over part of the border does.
  double max_reference_error_fraction = 0.2;
  // Least white-minus-black difference of the fitted levels at the marker centre, grey levels.
  double min_contrast_grey = 10;
};

// Black and white levels over the grid: planes a + b x + c y in grid coordinates.
struct GreyLevels {
  Eigen::Vector3d black = Eigen::Vector3d::Zero();
  Eigen::Vector3d white = Eigen::Vector3d::Zero();

  double black_at(double x, double y) const { return black(0) + black(1) * x + black(2) * y; }
  double white_at(double x, double y) const { return white(0) + white(1) * x + white(2) * y; }
  double threshold(double x, double y) const { return 0.5 * (black_at(x, y) + white_at(x, y)); }
};

struct DecodedCells {
  CodeMatch match;
  double margin = 0;  // smallest |data cell grey - threshold|
  GreyLevels levels;
};

class FamilyDecoder {
 public:
  FamilyDecoder(const MarkerFamily& family, int max_bit_errors);
  const MarkerFamily& family() const { return lookup_.family(); }

  // The match of `greys` (sampled with the quad's first corner as top-left), or nullopt when the
  // reference cells or the contrast say it is no marker of this family or the code is too far
  // from every id.
  //
  // The threshold is the middle of two planes (a + b x + c y) fitted to the black and to the white
  // reference cells, so a light gradient across the marker does not flip cells; the fit is done
  // again without the reference cells that disagree with it (an occluder), and those are what
  // max_reference_error_fraction bounds.
  std::optional<DecodedCells> decode(const CellGreys& greys, const DecodeLimits& limits) const;

 private:
  struct Reference {
    int x = 0;
    int y = 0;
    bool white = false;
  };
  CodeLookup lookup_;
  std::vector<Reference> references_;
};

}  // namespace waymark::internal
