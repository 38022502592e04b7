#include <waymark/detect/internal/cell_decoding.h>

#include <waymark/detect/internal/blurred_cells.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace waymark::internal {
namespace {

// A data cell closer to the threshold than this fraction of the black-to-white step is uncertain.
constexpr double kUncertainFraction = 0.1;
// So is a data cell whose samples spread over more than this fraction of the step.
constexpr double kMaxSpreadFraction = 0.6;

// A shadow keeps at least this fraction of the light, and so of the contrast, on its side; a dark
// occluder over the quiet zone keeps far less.
constexpr double kMinShadowContrastFraction = 0.25;

// Whether the contrast on the two sides of the levels' step is that of one print under two lights.
bool shadow_like(const GreyLevels& levels, double centre, double min_contrast_grey) {
  const double plane_contrast = (levels.white(0) + (levels.white(1) + levels.white(2)) * centre) -
                                (levels.black(0) + (levels.black(1) + levels.black(2)) * centre);
  const double stepped_contrast = plane_contrast + levels.white_step - levels.black_step;
  const double low = std::min(plane_contrast, stepped_contrast);
  const double high = std::max(plane_contrast, stepped_contrast);
  return low >= min_contrast_grey && low >= kMinShadowContrastFraction * high;
}

}  // namespace

FamilyDecoder::FamilyDecoder(const MarkerFamily& family, int max_bit_errors)
    : lookup_(family, max_bit_errors), foreign_(family, max_bit_errors) {
  std::vector<Eigen::Vector2d> white_positions;
  for (const ReferenceCell& r : references()) {
    if (r.white) white_positions.emplace_back(r.cell.x + 0.5, r.cell.y + 0.5);
  }
  step_search_ = LightStepSearch(white_positions);
}

std::optional<FamilyDecoder::FittedLevels> FamilyDecoder::fit_reference_levels(
    const CellGreys& greys, const LightStep* step) const {
  const MarkerFamily& fam = family();
  FittedLevels fitted;
  fitted.levels.step = step ? std::optional<LightStep>(*step) : std::nullopt;
  std::vector<bool> use(references().size(), true);
  std::vector<LevelSample> black_samples;
  std::vector<LevelSample> white_samples;
  for (int pass = 0; pass < 2; ++pass) {
    black_samples.clear();
    white_samples.clear();
    for (std::size_t i = 0; i < references().size(); ++i) {
      const ReferenceCell& r = references()[i];
      // A cell of either colour tells nothing of the levels.
      if (!use[i] || r.either) continue;
      (r.white ? white_samples : black_samples)
          .push_back(LevelSample{r.cell.x + 0.5, r.cell.y + 0.5, greys.at(r.cell.x, r.cell.y)});
    }
    if (!fit_level(black_samples, step, fitted.levels.black, fitted.levels.black_step) ||
        !fit_level(white_samples, step, fitted.levels.white, fitted.levels.white_step)) {
      return std::nullopt;
    }
    for (std::size_t i = 0; i < references().size(); ++i) {
      const ReferenceCell& r = references()[i];
      fitted.colours[i] =
          greys.at(r.cell.x, r.cell.y) > fitted.levels.threshold(r.cell.x + 0.5, r.cell.y + 0.5);
    }
    settle_either_cells(fam, fitted.colours);
    fitted.disagreeing = 0;
    for (std::size_t i = 0; i < references().size(); ++i) {
      use[i] = fitted.colours[i] == references()[i].white;
      if (!use[i]) ++fitted.disagreeing;
    }
    if (fitted.disagreeing == 0) break;
  }
  return fitted;
}

std::optional<DecodedCells> FamilyDecoder::decode(const CellGreys& greys,
                                                  const DecodeLimits& limits) const {
  const MarkerFamily& fam = family();
  const std::optional<FittedLevels> planes = fit_reference_levels(greys, nullptr);
  if (!planes) return std::nullopt;
  bool near_an_id = false;
  const std::optional<DecodedCells> decoded = read_cells(greys, *planes, limits, &near_an_id);
  // A shadow edge across the marker is a step in the light that planes only smear: cells near it
  // read with a poor margin and the levels are off there (the grid check needs them right). It
  // is looked for only once the planes read a code, which keeps its search off the clutter.
  if (!decoded) {
    return limits.read_through_blur && near_an_id ? read_blurred(greys, *planes, limits)
                                                  : std::nullopt;
  }
  std::vector<LevelSample> whites;
  for (const ReferenceCell& r : references()) {
    if (r.white)
      whites.push_back(LevelSample{r.cell.x + 0.5, r.cell.y + 0.5, greys.at(r.cell.x, r.cell.y)});
  }
  const std::optional<LightStep> step = step_search_.find(whites, limits.min_contrast_grey);
  if (!step) return decoded;
  const std::optional<FittedLevels> stepped = fit_reference_levels(greys, &*step);
  if (!stepped || stepped->disagreeing > planes->disagreeing ||
      !shadow_like(stepped->levels, 0.5 * fam.grid_cells(), limits.min_contrast_grey)) {
    return decoded;
  }
  std::optional<DecodedCells> decoded_stepped = read_cells(greys, *stepped, limits);
  return decoded_stepped ? decoded_stepped : decoded;
}

std::optional<DecodedCells> FamilyDecoder::read_cells(const CellGreys& greys,
                                                      const FittedLevels& fitted,
                                                      const DecodeLimits& limits,
                                                      bool* near_an_id) const {
  const MarkerFamily& fam = family();
  const GreyLevels& levels = fitted.levels;
  if (fitted.disagreeing >
      limits.max_reference_error_fraction * static_cast<double>(references().size())) {
    return std::nullopt;
  }
  const double centre = 0.5 * fam.grid_cells();
  if (levels.white_at(centre, centre) - levels.black_at(centre, centre) <
      limits.min_contrast_grey) {
    return std::nullopt;
  }

  double margin = std::numeric_limits<double>::infinity();
  int uncertain = 0;
  const std::uint64_t code = fam.read_code([&](const MarkerCell& cell) {
    const double cx = cell.x + 0.5;
    const double cy = cell.y + 0.5;
    const double b = levels.black_at(cx, cy);
    const double w = levels.white_at(cx, cy);
    const double threshold = 0.5 * (b + w);
    const double grey = greys.at(cell.x, cell.y);
    margin = std::min(margin, std::abs(grey - threshold));
    if (std::abs(grey - threshold) < kUncertainFraction * (w - b) ||
        greys.spread(cell.x, cell.y) > kMaxSpreadFraction * (w - b)) {
      ++uncertain;
    }
    return grey > threshold;
  });
  const std::optional<CodeMatch> match = lookup_.find(code);
  if (!match) return std::nullopt;
  if (!trusted(code, *match, uncertain, fitted.disagreeing, fitted.colours, limits)) {
    if (near_an_id) *near_an_id = true;
    return std::nullopt;
  }
  return DecodedCells{*match, margin, levels};
}

std::optional<DecodedCells> FamilyDecoder::read_blurred(const CellGreys& greys,
                                                        const FittedLevels& fitted,
                                                        const DecodeLimits& limits) const {
  const MarkerFamily& fam = family();
  const int cells = fam.grid_cells();
  std::vector<bool> start(static_cast<std::size_t>(cells * cells));
  for (int y = 0; y < cells; ++y) {
    for (int x = 0; x < cells; ++x) {
      start[static_cast<std::size_t>(y * cells + x)] =
          greys.at(x, y) > fitted.levels.threshold(x + 0.5, y + 0.5);
    }
  }
  const std::optional<BlurredCells> blurred = read_blurred_cells(greys, fam, start);
  if (!blurred) return std::nullopt;
  const double centre = 0.5 * cells;
  if (blurred->levels.white_at(centre, centre) - blurred->levels.black_at(centre, centre) <
      limits.min_contrast_grey) {
    return std::nullopt;
  }
  const std::uint64_t code =
      fam.read_code([&](const MarkerCell& cell) { return blurred->is_white(cell, cells); });
  const std::optional<CodeMatch> match = lookup_.find(code);
  // The reference cells that the threshold read wrong are explained by the blur, not erased.
  if (!match ||
      !trusted(code, *match, blurred->uncertain, 0, printed_reference_colours(fam), limits)) {
    return std::nullopt;
  }
  return DecodedCells{*match, blurred->margin_grey, blurred->levels, true,
                      blurred->blur_sigma_cells};
}

bool FamilyDecoder::trusted(std::uint64_t code, const CodeMatch& match, int uncertain,
                            int disagreeing, const ReferenceColours& colours,
                            const DecodeLimits& limits) const {
  const MarkerFamily& fam = family();
  // Cells near the threshold are read as erasures: a code of minimum distance d tells its ids
  // apart with t errors and e erasures only while 2 t + e < d. Lettering, grids and other
  // marker-like clutter fall through here, as their "cells" straddle edges. A reading that
  // corrects bits while reference cells show the wrong colour is of a damaged marker or of none,
  // so those cells count as erasures too: parts of other markers fail here (the black ring of
  // apriltag_41h12 with a row of its outer data cells, read as apriltag_36h10 with 4 bits
  // corrected and 10 of 64 reference cells wrong), an occluded marker passes (opencv-doc's
  // chocclusion.jpg, aruco_6x6_250 id 10: 3 bits, 2 reference cells).
  const int erased = uncertain + (match.hamming > 0 ? disagreeing : 0);
  if (2 * match.hamming + erased >= std::max(1, fam.min_hamming())) return false;
  // On a small dense family even an unambiguous reading is one that clutter often gives. A
  // reading without corrections or uncertain cells is always taken: that rate is the family's own.
  if ((match.hamming > 0 || uncertain > 0) &&
      fam.random_match_fraction(match.hamming, uncertain) > limits.max_random_match_fraction) {
    return false;
  }
  // Another family's marker read in this family's cells: refused when its print explains the
  // cells at least as well as the id read does (a tie is no evidence for either).
  return !foreign_.rival(code, colours, match.hamming + disagreeing);
}

}  // namespace waymark::internal
