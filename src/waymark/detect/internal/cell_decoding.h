#pragma once
// Turns a quad's sampled cell greys into a marker of one family: checks the border (and quiet
// zone) cells, reads the data bits against a locally fitted threshold and looks the code up.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include <waymark/detect/internal/cell_sampling.h>
#include <waymark/detect/internal/grey_levels.h>
#include <waymark/markers/code_lookup.h>
#include <waymark/markers/family.h>
#include <waymark/markers/foreign_codes.h>

namespace waymark::internal {

struct DecodeLimits {
  // Fraction of the reference cells (fixed black/white cells and quiet ring) allowed to show the
  // wrong colour, as an occluder over part of the border does.
  double max_reference_error_fraction = 0.2;
  // Least white-minus-black difference of the fitted levels at the marker centre, grey levels.
  double min_contrast_grey = 10;
  // A reading with corrected bits or uncertain cells is refused when random codes would read as
  // some id with as many (the uncertain cells as erasures) more often than this
  // (MarkerFamily::random_match_fraction).
  double max_random_match_fraction = 1;
  // When the threshold between the reference levels reads cells near an id but cannot trust the
  // reading, read them again through a fitted blur (blurred_cells.h). Worth it only on small
  // cells, where blur spreads a cell into its neighbours; the caller decides from the cells' size
  // in pixels.
  bool read_through_blur = false;
};

struct DecodedCells {
  CodeMatch match;
  double margin = 0;  // smallest |data cell grey - threshold|
  GreyLevels levels;
  // Read through a fitted blur (DecodeLimits::read_through_blur): a reading the caller should
  // confirm at the pixels, as the blur model's freedom can make a pattern at another scale (a
  // 5x5 ArUco marker sampled as a 4x4 one's grid) look like a blurred marker.
  bool through_blur = false;
  double blur_sigma_cells = 0;  // the blur it measured (BlurredCells), when through_blur
};

class FamilyDecoder {
 public:
  FamilyDecoder(const MarkerFamily& family, int max_bit_errors);
  const MarkerFamily& family() const { return lookup_.family(); }

  // The match of `greys` (sampled with the quad's first corner as top-left), or nullopt when the
  // reference cells or the contrast say it is no marker of this family, the code is too far
  // from every id, or the cells lie at least as close to a marker of another built-in family
  // (foreign_codes.h: counting the data and reference cells that differ).
  //
  // The threshold is the middle of the black and white levels (grey_levels.h) fitted to the black
  // and to the white reference cells: planes, so a light gradient across the marker does not flip
  // cells. The fit is done again without the reference cells that disagree with it (an
  // occluder), and those are what max_reference_error_fraction bounds. When the planes read a
  // code and the white reference cells show a shadow edge across the marker, the cells are read
  // again with a step in the levels along it, and that reading (and its levels) is returned if
  // it leaves no more reference cells of the wrong colour, the shadowed side keeps at least a
  // quarter of the lit side's contrast (as a shadow does and a dark occluder over the quiet zone
  // does not) and it reads a code too.
  std::optional<DecodedCells> decode(const CellGreys& greys, const DecodeLimits& limits) const;

 private:
  std::span<const ReferenceCell> references() const { return family().reference_cells(); }
  struct FittedLevels {
    GreyLevels levels;
    ReferenceColours colours;  // the reference cells' colours under the levels, settled
    int disagreeing = 0;       // reference cells of the wrong colour under the levels
  };
  // Levels fitted to the reference cells (with a step along `step` when given), then again
  // without those that disagree with the first fit.
  std::optional<FittedLevels> fit_reference_levels(const CellGreys& greys,
                                                   const LightStep* step) const;

  // The match read from the data cells against `fitted`'s threshold, or nullopt (too many
  // reference cells of the wrong colour, too little contrast, no id close enough, a reading not
  // trusted). `near_an_id`, when given, is set when the cells lie within the correction of an id
  // but the reading was not trusted: what a blurred marker gives, and clutter seldom does.
  std::optional<DecodedCells> read_cells(const CellGreys& greys, const FittedLevels& fitted,
                                         const DecodeLimits& limits,
                                         bool* near_an_id = nullptr) const;

  // The match read through a fitted blur (blurred_cells.h), started from `fitted`'s threshold.
  std::optional<DecodedCells> read_blurred(const CellGreys& greys, const FittedLevels& fitted,
                                           const DecodeLimits& limits) const;

  // Whether a reading of `code` as `match` with `uncertain` cells and `disagreeing` reference
  // cells of the wrong colour (`colours`) tells its id apart: within the code's distance, not
  // what clutter often gives, and not better explained by another family's print.
  bool trusted(std::uint64_t code, const CodeMatch& match, int uncertain, int disagreeing,
               const ReferenceColours& colours, const DecodeLimits& limits) const;

  CodeLookup lookup_;
  ForeignCodes foreign_;
  LightStepSearch step_search_;  // over the white references, in references()' order
};

}  // namespace waymark::internal
