#pragma once
// Sub-pixel corners: each side of a quad is re-measured at full resolution from grey profiles
// across it, and the corners are the intersections of the measured side lines.

#include <optional>

#include <opencv2/core/mat.hpp>

#include <waymark/detect/internal/quad_fit.h>

namespace waymark::internal {

// Refines `quad` (clockwise on screen) in the full-resolution `gray`. For each side, grey
// profiles are sampled along its normal at points spread over its middle 80 %, and each gives one
// edge point by one of two estimators, chosen per side from its edge width (the step over the
// steepest one-pixel difference, median over the profiles):
//  * sharp edges: the area under the normalised step (the integral of (grey - dark) /
//    (light - dark) across the profile), unbiased for the box filter of a sensor pixel, unlike a
//    gradient peak or a threshold crossing between pixels. The dark and light levels are the
//    medians of the ends of the five nearest profiles; in the second pass only the samples within
//    2 px of the side are used, which hold the whole step and less noise.
//  * blurred edges (width above 2.2 px, a Gaussian blur of sigma 0.7 px or more, motion blur):
//    the centroid of the top of the gradient's peak (samples every 0.5 px). Blur spreads
//    the step into the neighbouring cell edges (the next cell inward, the quiet zone's edge
//    outward), which bias the area by up to a fifth of a pixel; the peak's top is barely touched
//    by them and stays centred under any symmetric blur.
// Side lines are fitted by least squares, with profiles more than 2.5 robust sigmas (and 0.25 px)
// off dropped (occluders, nicks), and intersected; the whole is done twice, the second time about
// the refined quad. `border_cells` (cells along the border square's side) bounds each profile's
// reach so it stays within the border cell and the cell outside it. `max_shift_px` is how far the
// input quad's sides may be off: edge points further than that from the side (the second time:
// 0.5 px) are not used, which drops the edges of an occluder lying within the border cell. nullopt
// when a side has too few consistent profiles or a corner moves by more than `max_shift_px`.
std::optional<Quad> refine_quad(const cv::Mat& gray, const Quad& quad, bool dark_inside,
                                int border_cells, double max_shift_px);

// refine_quad()'s two passes apart, for a caller that replaces the second pass's result anyway
// when a later fit succeeds (the marker detector's pattern fit). locate_quad() is the first pass
// alone, unchecked: a corner it moves by more than max_shift_px may still come back with the
// second pass. finish_quad() is the second pass about its result `located`, checked against the
// input `quad` as refine_quad() checks (within_shift). refine_quad() is the one after the other.
std::optional<Quad> locate_quad(const cv::Mat& gray, const Quad& quad, bool dark_inside,
                                int border_cells, double max_shift_px);
std::optional<Quad> finish_quad(const cv::Mat& gray, const Quad& located, const Quad& quad,
                                bool dark_inside, int border_cells, double max_shift_px);
// Whether every corner of `refined` lies within max_shift_px of `quad`'s and `refined` is still
// clockwise: refine_quad()'s check of its result.
bool within_shift(const Quad& refined, const Quad& quad, double max_shift_px);

}  // namespace waymark::internal
