#pragma once
// Sub-pixel refinement of a decoded marker from its whole known pattern. Once a marker's code is
// read, every cell edge is known, not only the border's four sides: on a small marker (cells of
// 1.3..2.5 px) the interior edges hold most of the information about where the grid lies, and
// fitting them all at once is not pulled by the neighbouring edges as a line fit to one side is.

#include <cstdint>
#include <optional>

#include <opencv2/core/mat.hpp>

#include <waymark/core/homography.h>
#include <waymark/markers/family.h>

namespace waymark::internal {

struct PatternFit {
  // Grid coordinates (cell (x, y) spans [x, x+1] x [y, y+1], printed square [0, cells]) to pixels.
  Homography grid_to_image;
  // The fitted blur: the sigma (px) of the Gaussian that, with the pixel's own area, best explains
  // the edges.
  double blur_sigma_px = 0;
  // Root mean square of the grey residuals over the fitted pixels before (at the input
  // homography) and after (at the last evaluated step, which the final step, if taken unevaluated,
  // moves by less than 0.05 px).
  double rms_before_grey = 0;
  double rms_after_grey = 0;
  // Whether the fit explains the pixels to the noise (below); only a fit that does is one to take
  // corners from. The others are returned only when asked for, as evidence of the pattern.
  bool explains_to_noise = true;
};

// Photometric least-squares fit of the marker's grid to `gray`. The model image is
//   grey(p) = dark(p) + (light(p) - dark(p)) * coverage(p),
// where coverage is the known binary pattern (the grid's cells as `family.is_white(sampled_code,
// cell)` says, plus the white quiet ring when the printed square ends in a black ring) mapped
// through the homography and blurred by a Gaussian standing for the optics and the pixel's own
// area (each axis of the grid gets the marginal sigma of that Gaussian under the local Jacobian,
// exact for straight edges, which is all but the cells' corners), and dark, light are planes over
// the marker. Levenberg-Marquardt over 11 parameters (8 of a homography update, the blur's
// variance, the dark and contrast levels; the planes are solved linearly at every step), on the
// pixels with cells of both colours within 1 px inside the known pattern (every other one, as a
// checkerboard, on markers of 12 px and more, and a sparser lattice of about 240 of them on larger
// markers, so that the cost stays bounded), with Huber weights so that a few occluded pixels do
// not pull the grid. The blur starts at whichever of a few round sigmas (0.4 .. 1.9 px) explains
// the start best. `grid_to_image` is the start (the edge-refined border); nullopt unless the fit
// converges, lowers the residual, explains the pixels to a fifth of the contrast and to 3 times
// `noise_grey` (the image's noise sigma, grey levels) plus 2 % of the contrast (rms: beyond, the
// model is wrong there, as under motion blur or a highlight), and moves no printed-square corner by
// more than `max_corner_shift_cells` of a cell: the caller then keeps its start.
// For a reading through blur (blurred_cells.h), which the pattern's presence must confirm:
//  * `start_sigma_px` > 0 replaces the start's blur search with the blur the reading measured
//    (from the round sigmas' smallest, the fit does not reach a blur of 1.2 px on a 20 px marker
//    within its evaluations);
//  * `confirming_rms_fraction` > 0 also returns a fit that explains the pixels to that fraction
//    of the contrast but not to the noise, with explains_to_noise false: phone-style sharpening
//    leaves blurred markers at 2 to 9 % of the contrast, while a pattern at another scale that a
//    blurred reading took for a marker (a 4x4 ArUco marker read as a 5x5 one) stays above 11 %.
std::optional<PatternFit> refine_pattern(const cv::Mat& gray, const Homography& grid_to_image,
                                         const MarkerFamily& family, std::uint64_t sampled_code,
                                         double max_corner_shift_cells, double noise_grey,
                                         double start_sigma_px = 0,
                                         double confirming_rms_fraction = 0);

}  // namespace waymark::internal
