#include <waymark/boards/checkerboard_detector.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <opencv2/core/mat.hpp>

#include <waymark/boards/internal/binomial_blur.h>
#include <waymark/boards/internal/board_orientation.h>
#include <waymark/boards/internal/corner_grid.h>
#include <waymark/boards/internal/corner_refinement.h>
#include <waymark/boards/internal/half_size.h>
#include <waymark/boards/internal/saddle_candidates.h>
#include <waymark/boards/internal/x_junction.h>
#include <waymark/core/error.h>

namespace waymark {
namespace {

// Ring test radius on every level: small enough for 3-px squares on the level (6 px at full
// size via level 1), large enough to see past a blurred junction's centre.
constexpr double kLevelRingRadiusPx = 2.5;
constexpr int kMinLevelSidePx = 32;

void require(bool ok, const std::string& what) {
  if (!ok) throw InvalidArgument("CheckerboardDetectorOptions: " + what);
}

cv::Mat wrap(const GrayImageView& image) {
  return cv::Mat(image.height, image.width, CV_8UC1, const_cast<std::uint8_t*>(image.data),
                 static_cast<std::size_t>(image.stride_bytes));
}

// Levels in the order they are searched (see the header).
std::vector<int> search_order(const CheckerboardDetectorOptions& options, int width, int height) {
  std::vector<int> order;
  int levels = 0;  // levels that exist beyond level 0
  while (levels < options.coarsest_level &&
         std::min(width, height) >> (levels + 1) >= kMinLevelSidePx) {
    ++levels;
  }
  if (levels >= 1) order.push_back(1);
  if (options.search_full_resolution || levels == 0) order.push_back(0);
  for (int level = 2; level <= levels; ++level) order.push_back(level);
  return order;
}

// Distance to the nearest lattice neighbour of node (i, j) in a row-major width x height grid.
double local_spacing_px(const std::vector<Eigen::Vector2d>& grid_px, int width, int height, int i,
                        int j) {
  double spacing = std::numeric_limits<double>::infinity();
  const Eigen::Vector2d& p = grid_px[j * width + i];
  if (i > 0) spacing = std::min(spacing, (grid_px[j * width + i - 1] - p).norm());
  if (i + 1 < width) spacing = std::min(spacing, (grid_px[j * width + i + 1] - p).norm());
  if (j > 0) spacing = std::min(spacing, (grid_px[(j - 1) * width + i] - p).norm());
  if (j + 1 < height) spacing = std::min(spacing, (grid_px[(j + 1) * width + i] - p).norm());
  return spacing;
}

// Ring radius for the full-resolution X-junction test: inside the corner's four squares.
double full_resolution_ring_px(double spacing_px) {
  return std::clamp(0.25 * spacing_px, 1.5, 8.0);
}

// Refines every lattice node at full resolution; nullopt if any fit fails or a node that was
// only predicted turns out not to be an X-junction.
std::optional<std::vector<Eigen::Vector2d>> refine_lattice(
    const GrayImageView& image, const internal::CornerGrid& lattice, int level,
    const CheckerboardDetectorOptions& options) {
  const double scale = 1 << level;
  // Level pixel x covers full-size pixels [scale*x, scale*x + scale - 1]: its centre is there.
  std::vector<Eigen::Vector2d> initial;
  initial.reserve(lattice.positions_px.size());
  for (const Eigen::Vector2d& p : lattice.positions_px) {
    initial.push_back(scale * p + Eigen::Vector2d::Constant(0.5 * (scale - 1)));
  }
  std::vector<Eigen::Vector2d> refined(initial.size());
  internal::CornerRefiner refiner;
  for (int j = 0; j < lattice.height; ++j) {
    for (int i = 0; i < lattice.width; ++i) {
      const int k = j * lattice.width + i;
      const double spacing = local_spacing_px(initial, lattice.width, lattice.height, i, j);
      internal::CornerRefinementOptions refinement;
      refinement.half_window_px =
          std::clamp(static_cast<int>(0.4 * spacing), 2, options.max_refinement_half_window_px);
      const auto corner = refiner.refine(image, initial[k], refinement);
      if (!corner) return std::nullopt;
      if (lattice.predicted[k] &&
          !internal::classify_x_junction(image, *corner, full_resolution_ring_px(spacing),
                                         options.min_corner_contrast)) {
        return std::nullopt;
      }
      refined[k] = *corner;
    }
  }
  return refined;
}

}  // namespace

void CheckerboardDetectorOptions::validate() const {
  require(min_corner_contrast >= 1 && min_corner_contrast <= 255,
          "min_corner_contrast must be in [1, 255] grey levels, got " +
              std::to_string(min_corner_contrast));
  require(coarsest_level >= 0 && coarsest_level <= 6,
          "coarsest_level must be in [0, 6], got " + std::to_string(coarsest_level));
  require(max_candidates >= 0, "max_candidates must be 0 (automatic) or positive, got " +
                                   std::to_string(max_candidates));
  require(max_seeds >= 1, "max_seeds must be at least 1, got " + std::to_string(max_seeds));
  require(grid_tolerance >= 0.05 && grid_tolerance <= 0.5,
          "grid_tolerance must be in [0.05, 0.5] (a fraction of the square side), got " +
              std::to_string(grid_tolerance));
  require(max_missing_corners >= 0,
          "max_missing_corners must not be negative, got " + std::to_string(max_missing_corners));
  require(max_refinement_half_window_px >= 2 &&
              max_refinement_half_window_px <= internal::kMaxRefinementHalfWindowPx,
          "max_refinement_half_window_px must be in [2, 32], got " +
              std::to_string(max_refinement_half_window_px));
  require(
      min_square_alternation >= 0.5 && min_square_alternation <= 1,
      "min_square_alternation must be in [0.5, 1], got " + std::to_string(min_square_alternation));
}

CheckerboardDetector::CheckerboardDetector(CheckerboardGrid grid,
                                           CheckerboardDetectorOptions options)
    : grid_(grid), options_(options) {
  grid_.validate();
  options_.validate();
}

std::optional<CheckerboardDetection> CheckerboardDetector::detect(
    const GrayImageView& image) const {
  if (image.empty()) {
    throw InvalidArgument("checkerboard detection for " + grid_.describe() +
                          " got an empty image; pass a decoded grayscale frame");
  }
  const int max_candidates =
      options_.max_candidates > 0 ? options_.max_candidates : 8 * grid_.corner_count() + 200;
  internal::CornerGridOptions grid_options;
  grid_options.max_seeds = options_.max_seeds;
  grid_options.tolerance = options_.grid_tolerance;
  grid_options.max_missing_corners = options_.max_missing_corners;
  internal::BoardOrientationOptions orientation_options;
  orientation_options.min_square_contrast = 0.5 * options_.min_corner_contrast;
  orientation_options.min_alternation = options_.min_square_alternation;

  // pyramid[n] is level n (2x2 means per level), built only as far as needed.
  std::vector<cv::Mat> pyramid = {wrap(image)};
  cv::Mat smoothed;
  for (const int level : search_order(options_, image.width, image.height)) {
    while (static_cast<int>(pyramid.size()) <= level) {
      cv::Mat next;
      internal::half_size(view_of(pyramid.back()), next);
      pyramid.push_back(next);
    }
    internal::binomial_blur5(view_of(pyramid[level]), smoothed);
    const auto candidates = internal::find_saddle_candidates(
        view_of(smoothed), options_.min_corner_contrast, kLevelRingRadiusPx, max_candidates);
    const auto lattice =
        internal::find_corner_grid(candidates, smoothed.cols, smoothed.rows, grid_, grid_options);
    if (!lattice) continue;
    const auto refined = refine_lattice(image, *lattice, level, options_);
    if (!refined) continue;
    const auto oriented = internal::orient_board(image, *refined, lattice->width, lattice->height,
                                                 grid_, orientation_options);
    if (!oriented) continue;

    CheckerboardDetection detection;
    detection.grid = grid_;
    detection.corners_px = oriented->corners_px;
    detection.orientation_ambiguous = oriented->ambiguous;
    detection.corner_quality.reserve(detection.corners_px.size());
    for (int row = 0; row < grid_.rows; ++row) {
      for (int col = 0; col < grid_.cols; ++col) {
        const double spacing =
            local_spacing_px(detection.corners_px, grid_.cols, grid_.rows, col, row);
        const double contrast = internal::ring_contrast(
            image, detection.corners_px[row * grid_.cols + col], full_resolution_ring_px(spacing));
        detection.corner_quality.push_back(std::clamp(contrast / 255, 0.0, 1.0));
      }
    }
    return detection;
  }
  return std::nullopt;
}

}  // namespace waymark
