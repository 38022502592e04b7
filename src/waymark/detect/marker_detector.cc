#include <waymark/detect/marker_detector.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <thread>

#include <opencv2/imgproc.hpp>

#include <waymark/core/error.h>
#include <waymark/core/homography.h>
#include <waymark/detect/internal/cell_decoding.h>
#include <waymark/detect/internal/claimed_markers.h>
#include <waymark/detect/internal/edge_refinement.h>
#include <waymark/detect/internal/grid_check.h>
#include <waymark/detect/internal/noise.h>
#include <waymark/detect/internal/pattern_refinement.h>
#include <waymark/detect/internal/quad_candidates.h>
#include <waymark/markers/code_lookup.h>

namespace waymark {
namespace {

using internal::Quad;

// Decoded markers whose printed square is smaller than this (px) get their grid fitted to the
// whole pattern (pattern_refinement.h). Up to there the interior edges add much to the border's
// sides under blur, noise and low contrast (bench/markers varied, 20-120 px: corner RMSE 0.114 px
// fitted under 20 px, 0.068 under 60, 0.069 at every size); above, the sides are long enough alone.
constexpr double kPatternFitMaxSidePx = 60;
// The pattern fit may move a corner by at most this fraction of a cell from the edge-refined one:
// on 10-14 px markers the border's sides alone are sometimes off by 0.4-0.8 px (half a cell), which
// the fit corrects; a whole cell is where a grid shifted by one cell could match.
constexpr double kPatternFitMaxShiftCells = 0.6;

// A border cell thinner than this (px) gives the side profiles of edge_refinement.h no room: their
// inner ends fall in the data cells, and the refinement fails on about one marker in twelve at
// 10-14 px. Such a quad is decoded from the segmentation's corners (off by about half a pixel,
// under half a cell), and reported only once the pattern fit has placed its grid.
constexpr double kTinyBorderCellPx = 2.0;

// Cells of this size (px) and more are read from the edge refinement's first pass when the pattern
// fit will place the grid; smaller ones need the second pass's corners to read (bench/markers
// side_10_14 lost one marker of 32 read from the first pass).
constexpr double kLocatedReadMinCellPx = 3;

// Cells smaller than this (px) are read again through a fitted blur when the threshold reads them
// near an id but cannot trust the reading (cell_decoding.h). A soft focus of sigma 1..1.4 px, as in
// phone photos of printed ChArUco boards (cells of about 3 px), leaves isolated cells too faint for
// one threshold; on cells of 5 px and more the same blur leaves the cells' centres clear.
constexpr double kBlurReadMaxCellPx = 5;
// How well the whole pattern must explain the pixels (rms, fraction of the contrast) to confirm a
// reading through blur (pattern_refinement.h).
constexpr double kBlurReadConfirmingRmsFraction = 0.1;

// Families that are sampled alike: same grid, same border square, same polarity.
struct Layout {
  int cells = 0;
  int border_offset = 0;
  int border_side = 0;
  bool dark_inside = true;
  // Whether the families' reference cells include the quiet ring (a printed square that ends in a
  // black ring, family.h); all families of a layout share it.
  bool quiet_ring = true;
  std::vector<std::size_t> decoders;  // indices into Impl::decoders
};

struct Found {
  MarkerDetection detection;
  std::size_t family_index = 0;
  Homography grid_to_image;  // the grid's own orientation (before the code's rotation)
  Eigen::Vector2d centre_px;
  double side_px = 0;
};

// Better of two readings of one marker: fewer corrected bits, then the clearer cells.
bool better(const Found& a, const Found& b) {
  if (a.detection.hamming != b.detection.hamming) return a.detection.hamming < b.detection.hamming;
  return a.detection.margin > b.detection.margin;
}

// Whether two readings are of one marker: about the same centre and size.
bool same_place(const Found& a, const Found& b) {
  const double ratio = a.side_px / b.side_px;
  return ratio > 0.7 && ratio < 1.4 &&
         (a.centre_px - b.centre_px).norm() < 0.3 * std::min(a.side_px, b.side_px);
}

double mean_side(const Quad& quad) {
  double sum = 0;
  for (int k = 0; k < 4; ++k) sum += (quad[k] - quad[(k + 1) % 4]).norm();
  return sum / 4;
}

// Quads are read in tiers of sizes within this ratio of the tier's largest
// (MarkerDetector::detect): the quads within a marker's cells are at most half its side (a cell
// group of a 6x6 grid and more), so that a marker and the quads inside it fall into different
// tiers.
constexpr double kTierSideRatio = 0.6;

// By default neither the correction nor the uncertain cells of a reading may let more random
// codes than this decode (max_bit_errors).
constexpr double kMaxRandomMatchFraction = 0.02;

}  // namespace

int MarkerDetectorOptions::bit_errors_for(const MarkerFamily& family) const {
  if (max_bit_errors >= 0) return std::min(max_bit_errors, family.max_correctable_bits());
  int bits = family.max_correctable_bits();
  while (bits > 0 && family.random_match_fraction(bits) > kMaxRandomMatchFraction) --bits;
  return bits;
}

void MarkerDetectorOptions::validate() const {
  if (families.empty()) {
    throw InvalidArgument("MarkerDetectorOptions.families is empty: name at least one family");
  }
  std::set<std::string> seen;
  for (const std::string& name : families) {
    marker_family(name);  // throws for an unknown name
    if (!seen.insert(name).second) {
      throw InvalidArgument("MarkerDetectorOptions.families lists '" + name +
                            "' twice: give each family once");
    }
  }
  if (max_bit_errors < -1) {
    throw InvalidArgument("MarkerDetectorOptions.max_bit_errors is " +
                          std::to_string(max_bit_errors) +
                          ": use -1 (each family's bound) or a count >= 0");
  }
  if (decimation < 1 || decimation > 8) {
    throw InvalidArgument("MarkerDetectorOptions.decimation is " + std::to_string(decimation) +
                          ": use an integer from 1 (full resolution) to 8");
  }
  if (threads < 1) {
    throw InvalidArgument("MarkerDetectorOptions.threads is " + std::to_string(threads) +
                          ": use 1 or more");
  }
  if (min_contrast_grey < 1 || min_contrast_grey > 255) {
    throw InvalidArgument("MarkerDetectorOptions.min_contrast_grey is " +
                          std::to_string(min_contrast_grey) + ": use 1..255 grey levels");
  }
  if (!(min_side_px >= 4) || !std::isfinite(min_side_px)) {
    throw InvalidArgument("MarkerDetectorOptions.min_side_px is " + std::to_string(min_side_px) +
                          ": use a finite side of at least 4 px");
  }
  if (!(max_border_error_fraction >= 0 && max_border_error_fraction <= 0.5)) {
    throw InvalidArgument("MarkerDetectorOptions.max_border_error_fraction is " +
                          std::to_string(max_border_error_fraction) + ": use 0..0.5");
  }
}

namespace {

// Where the corners a quad is read from come from.
enum class CornerSource {
  kSegmentation,  // unrefined: cells too small for the edge refinement (kTinyBorderCellPx)
  kFirstPass,     // the edge refinement's first pass; its second pass only if the fit fails
  kRefined,       // both passes of the edge refinement
};

}  // namespace

struct MarkerDetector::Impl {
  MarkerDetectorOptions options;
  std::vector<internal::FamilyDecoder> decoders;  // in the options' order
  std::vector<Layout> layouts;
  internal::QuadSearch search;

  explicit Impl(MarkerDetectorOptions opts) : options(std::move(opts)) {
    options.validate();
    double smallest_border_ratio = 1;
    for (const std::string& name : options.families) {
      const MarkerFamily& family = marker_family(name);
      decoders.emplace_back(family, options.bit_errors_for(family));
      const bool dark_inside = family.border_polarity() == BorderPolarity::kBlackInside;
      smallest_border_ratio =
          std::min(smallest_border_ratio,
                   static_cast<double>(family.border_side_cells()) / family.grid_cells());
      auto same = [&](const Layout& l) {
        return l.cells == family.grid_cells() && l.border_offset == family.border_offset_cells() &&
               l.border_side == family.border_side_cells() && l.dark_inside == dark_inside;
      };
      auto it = std::find_if(layouts.begin(), layouts.end(), same);
      if (it == layouts.end()) {
        const auto references = family.reference_cells();
        const bool quiet_ring = std::any_of(references.begin(), references.end(),
                                            [](const ReferenceCell& r) { return r.cell.x < 0; });
        layouts.push_back(Layout{family.grid_cells(),
                                 family.border_offset_cells(),
                                 family.border_side_cells(),
                                 dark_inside,
                                 quiet_ring,
                                 {}});
        it = layouts.end() - 1;
      }
      it->decoders.push_back(decoders.size() - 1);
      (dark_inside ? search.want_dark_inside : search.want_light_inside) = true;
    }
    if (!std::any_of(layouts.begin(), layouts.end(),
                     [](const Layout& l) { return l.dark_inside; })) {
      search.want_dark_inside = false;
    }
    search.decimation = options.decimation;
    search.min_contrast_grey = options.min_contrast_grey;
    search.cut_blob_necks = options.cut_blob_necks;
    search.min_side_px = std::max(4.0, options.min_side_px * smallest_border_ratio);
  }

  // The best reading of a quad over the layouts of its polarity.
  std::optional<Found> read_quad(const cv::Mat& gray, const internal::QuadCandidate& quad,
                                 double noise_grey) const;
  // The best reading of `layout` at `corners`; `finished` caches the edge refinement's second
  // pass (nullopt inside when it failed) for corners of the first pass.
  std::optional<Found> read_at(const cv::Mat& gray, const internal::QuadCandidate& quad,
                               const Layout& layout, const Quad& corners, CornerSource source,
                               double max_shift_px, double noise_grey,
                               std::optional<std::optional<Quad>>& finished) const;
  // Whether the pattern fit places the grid of a quad with these corners (kPatternFitMaxSidePx).
  bool pattern_fit_applies(const Layout& layout, const Quad& corners) const;
};

std::optional<Found> MarkerDetector::Impl::read_quad(const cv::Mat& gray,
                                                     const internal::QuadCandidate& quad,
                                                     double noise_grey) const {
  std::optional<Found> best;
  for (const Layout& layout : layouts) {
    if (layout.dark_inside != quad.dark_inside) continue;
    // The segmentation places sides to about a searched pixel.
    const double max_shift_px = 1.5 * options.decimation;
    Quad corners = quad.corners_px;
    CornerSource source = CornerSource::kRefined;
    if (options.refine_corners) {
      std::optional<Quad> refined =
          internal::locate_quad(gray, corners, quad.dark_inside, layout.border_side, max_shift_px);
      if (refined && internal::within_shift(*refined, corners, max_shift_px) &&
          pattern_fit_applies(layout, *refined) &&
          mean_side(*refined) / layout.border_side >= kLocatedReadMinCellPx) {
        source = CornerSource::kFirstPass;
      } else if (refined) {
        refined = internal::finish_quad(gray, *refined, quad.corners_px, quad.dark_inside,
                                        layout.border_side, max_shift_px);
      }
      if (refined) {
        corners = *refined;
      } else if (options.refine_from_pattern &&
                 mean_side(corners) / layout.border_side < kTinyBorderCellPx) {
        source = CornerSource::kSegmentation;
      } else {
        continue;
      }
    }
    std::optional<std::optional<Quad>> finished;
    std::optional<Found> found =
        read_at(gray, quad, layout, corners, source, max_shift_px, noise_grey, finished);
    // Beside a margin of paper narrower than a cell the first pass can leave a side up to a pixel
    // off, which the second pass recentres (edge_refinement.cc): tags on the faces of boxes
    // (bench/markers cubes, 1280x720: 2 of 47 lost when read from the first pass alone).
    if (!found && source == CornerSource::kFirstPass) {
      if (!finished) {
        finished = internal::finish_quad(gray, corners, quad.corners_px, quad.dark_inside,
                                         layout.border_side, max_shift_px);
      }
      if (*finished) {
        found = read_at(gray, quad, layout, **finished, CornerSource::kRefined, max_shift_px,
                        noise_grey, finished);
      }
    }
    if (found && (!best || better(*found, *best))) best = found;
  }
  return best;
}

bool MarkerDetector::Impl::pattern_fit_applies(const Layout& layout, const Quad& corners) const {
  return options.refine_corners && options.refine_from_pattern &&
         mean_side(corners) * layout.cells / layout.border_side < kPatternFitMaxSidePx;
}

std::optional<Found> MarkerDetector::Impl::read_at(
    const cv::Mat& gray, const internal::QuadCandidate& quad, const Layout& layout,
    const Quad& corners, CornerSource source, double max_shift_px, double noise_grey,
    std::optional<std::optional<Quad>>& finished) const {
  const double o = layout.border_offset;
  const double e = layout.border_offset + layout.border_side;
  auto grid_to_image_of = [&](const Quad& quad_corners) {
    return Homography::from_points({Eigen::Vector2d(o, o), Eigen::Vector2d(e, o),
                                    Eigen::Vector2d(e, e), Eigen::Vector2d(o, e)},
                                   quad_corners);
  };
  const std::optional<Homography> grid_to_image = grid_to_image_of(corners);
  if (!grid_to_image) return std::nullopt;
  const std::optional<internal::CellGreys> greys =
      internal::sample_cells(gray, *grid_to_image, layout.cells, layout.quiet_ring);
  if (!greys) return std::nullopt;
  internal::DecodeLimits limits{options.max_border_error_fraction, 0.5 * options.min_contrast_grey,
                                options.max_bit_errors < 0 ? kMaxRandomMatchFraction : 1.0};
  // A reading through blur is kept only once the pattern fit confirms it (below). Tiny cells
  // are left to the segmentation's path (kTinyBorderCellPx), whose readings the fit must place.
  const double cell_px = mean_side(corners) / layout.border_side;
  limits.read_through_blur = options.refine_corners && options.refine_from_pattern &&
                             cell_px >= kTinyBorderCellPx && cell_px < kBlurReadMaxCellPx;
  std::optional<Found> best;
  for (std::size_t index : layout.decoders) {
    const std::optional<internal::DecodedCells> decoded = decoders[index].decode(*greys, limits);
    if (!decoded || (quad.gap_bridged && decoded->match.hamming > 0)) continue;
    const MarkerFamily& family = decoders[index].family();
    const std::uint64_t sampled_code =
        family.rotate(family.code(decoded->match.id), decoded->match.rotation);
    if (!internal::cell_edges_agree(gray, *grid_to_image, family, sampled_code, *greys,
                                    decoded->levels)) {
      continue;
    }
    Homography fitted = *grid_to_image;
    bool pattern_fitted = false;
    bool pattern_confirmed = false;
    if (pattern_fit_applies(layout, corners)) {
      const std::optional<internal::PatternFit> fit = internal::refine_pattern(
          gray, *grid_to_image, family, sampled_code, kPatternFitMaxShiftCells, noise_grey,
          decoded->blur_sigma_cells * cell_px,
          decoded->through_blur ? kBlurReadConfirmingRmsFraction : 0.0);
      pattern_confirmed = fit.has_value();
      if (fit && fit->explains_to_noise) {
        fitted = fit->grid_to_image;
        pattern_fitted = true;
      }
    }
    if ((source == CornerSource::kSegmentation && !pattern_fitted) ||
        (decoded->through_blur && !pattern_confirmed)) {
      continue;
    }
    if (source == CornerSource::kFirstPass && !pattern_fitted) {
      if (!finished) {
        finished = internal::finish_quad(gray, corners, quad.corners_px, quad.dark_inside,
                                         layout.border_side, max_shift_px);
      }
      const std::optional<Homography> finished_grid =
          *finished ? grid_to_image_of(**finished) : std::nullopt;
      if (!finished_grid) continue;
      fitted = *finished_grid;
    }
    const Quad printed = fitted.map_square(layout.cells);
    // The search finds quads down to the smallest border square of any configured family, so a
    // pattern inside a larger marker can read as a smaller family's marker below the size
    // asked for (a 4x4 ArUco code in apriltag_52h13's data at under a pixel per cell).
    if (mean_side(printed) < options.min_side_px) continue;
    Found found;
    found.family_index = index;
    found.grid_to_image = fitted;
    found.detection.family = &decoders[index].family();
    found.detection.id = decoded->match.id;
    found.detection.corners_px = marker_corners_from_quad(printed, decoded->match.rotation);
    found.detection.hamming = decoded->match.hamming;
    found.detection.margin = decoded->margin;
    found.centre_px = 0.25 * (printed[0] + printed[1] + printed[2] + printed[3]);
    found.side_px = mean_side(printed);
    if (!best || better(found, *best)) best = found;
  }
  return best;
}

MarkerDetector::MarkerDetector(MarkerDetectorOptions options)
    : impl_(std::make_unique<Impl>(std::move(options))) {}
MarkerDetector::~MarkerDetector() = default;
MarkerDetector::MarkerDetector(MarkerDetector&&) noexcept = default;
MarkerDetector& MarkerDetector::operator=(MarkerDetector&&) noexcept = default;

std::vector<MarkerDetection> MarkerDetector::detect(const GrayImageView& image) const {
  const MarkerDetectorOptions& opts = impl_->options;
  // An image thinner than the decimation would shrink to nothing, and holds no marker anyway.
  if (image.empty() || image.width < opts.decimation || image.height < opts.decimation) return {};
  // A header over the caller's pixels; nothing writes to it.
  const cv::Mat gray(image.height, image.width, CV_8UC1, const_cast<std::uint8_t*>(image.data),
                     static_cast<std::size_t>(image.stride_bytes));
  cv::Mat searched = gray;
  if (opts.decimation > 1) {
    const int d = opts.decimation;
    cv::resize(gray, searched, cv::Size(gray.cols / d, gray.rows / d), 0, 0, cv::INTER_AREA);
  }
  // The image's noise, full resolution: the pattern fit's residual is judged against it
  // (pattern_refinement.h), and at full resolution the search's smoothing. Not measured when
  // neither is done.
  const bool fits_patterns = opts.refine_corners && opts.refine_from_pattern;
  const double noise_grey = fits_patterns || (opts.adapt_to_noise && opts.decimation == 1)
                                ? internal::estimate_noise_grey(gray)
                                : 0;
  if (opts.adapt_to_noise) {
    const double searched_noise_grey =
        opts.decimation > 1 ? internal::estimate_noise_grey(searched) : noise_grey;
    const double sigma_px =
        internal::search_smoothing_sigma_px(searched_noise_grey, opts.min_contrast_grey);
    if (sigma_px > 0) {
      cv::Mat smoothed;
      cv::GaussianBlur(searched, smoothed, cv::Size(), sigma_px, sigma_px, cv::BORDER_REPLICATE);
      searched = smoothed;
    }
  }
  const std::vector<internal::QuadCandidate> candidates =
      internal::find_quad_candidates(searched, impl_->search);

  // Larger quads first, in tiers of similar size: a quad within the cells of a marker read in an
  // earlier tier is not read (claimed_markers.h). Within a tier the quads are read independently,
  // in parallel when there are many; the tiers keep the result independent of the thread count.
  std::vector<std::size_t> order(candidates.size());
  std::vector<double> sides(candidates.size());
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    order[i] = i;
    sides[i] = mean_side(candidates[i].corners_px);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return sides[a] > sides[b]; });
  std::vector<std::optional<Found>> results(candidates.size());
  internal::ClaimedMarkers claimed;
  std::vector<std::size_t> tier;
  for (std::size_t start = 0; start < order.size();) {
    std::size_t end = start;
    while (end < order.size() && sides[order[end]] >= kTierSideRatio * sides[order[start]]) ++end;
    tier.clear();
    for (std::size_t k = start; k < end; ++k) {
      if (claimed.empty() || !claimed.covers(candidates[order[k]].corners_px)) {
        tier.push_back(order[k]);
      }
    }
    auto work = [&](std::size_t first, std::size_t step) {
      for (std::size_t k = first; k < tier.size(); k += step) {
        results[tier[k]] = impl_->read_quad(gray, candidates[tier[k]], noise_grey);
      }
    };
    const std::size_t threads = std::min<std::size_t>(static_cast<std::size_t>(opts.threads),
                                                      std::max<std::size_t>(1, tier.size() / 16));
    if (threads <= 1) {
      work(0, 1);
    } else {
      std::vector<std::thread> pool;
      for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(work, t, threads);
      work(0, threads);
      for (std::thread& thread : pool) thread.join();
    }
    for (std::size_t i : tier) {
      if (results[i]) claimed.add(*results[i]->detection.family, results[i]->grid_to_image);
    }
    start = end;
  }

  // One marker can be read from several boundaries (a reversed border's ring gives two); keep the
  // best reading of each place. Readings sorted by x meet only neighbours within the largest side.
  std::vector<Found> readings;
  for (std::optional<Found>& result : results) {
    if (result) readings.push_back(std::move(*result));
  }
  std::sort(readings.begin(), readings.end(),
            [](const Found& a, const Found& b) { return a.centre_px.x() < b.centre_px.x(); });
  double largest_side = 0;
  for (const Found& r : readings) largest_side = std::max(largest_side, r.side_px);
  std::vector<bool> dropped(readings.size(), false);
  for (std::size_t i = 0; i < readings.size(); ++i) {
    for (std::size_t j = i + 1; j < readings.size() && !dropped[i]; ++j) {
      if (readings[j].centre_px.x() - readings[i].centre_px.x() > 0.3 * largest_side) break;
      if (dropped[j] || !same_place(readings[i], readings[j])) continue;
      dropped[better(readings[j], readings[i]) ? i : j] = true;
    }
  }
  std::vector<Found> found;
  for (std::size_t i = 0; i < readings.size(); ++i) {
    if (!dropped[i]) found.push_back(readings[i]);
  }
  std::sort(found.begin(), found.end(), [](const Found& a, const Found& b) {
    if (a.family_index != b.family_index) return a.family_index < b.family_index;
    if (a.detection.id != b.detection.id) return a.detection.id < b.detection.id;
    if (a.centre_px.y() != b.centre_px.y()) return a.centre_px.y() < b.centre_px.y();
    return a.centre_px.x() < b.centre_px.x();
  });
  std::vector<MarkerDetection> detections;
  detections.reserve(found.size());
  for (const Found& f : found) detections.push_back(f.detection);
  return detections;
}

const MarkerDetectorOptions& MarkerDetector::options() const { return impl_->options; }

}  // namespace waymark
