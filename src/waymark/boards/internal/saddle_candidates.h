#pragma once
// Candidate checkerboard corners in one (smoothed) pyramid level: local maxima of a saddle
// response that pass the X-junction ring test.
//
// The response is minus the determinant of the image Hessian, measured with finite
// differences two pixels apart: R = fxy^2 - fxx * fyy. It is large at the saddle point of an
// X-junction for any rotation, zero along straight edges and negative on blobs (the saddle
// measure used by e.g. Chen & Zhang, "A new sub-pixel detector for X-corners in camera
// calibration targets", WSCG 2005). L-corners reach a quarter of it and are then rejected by the
// ring test (x_junction.h).

#include <vector>

#include <Eigen/Core>

#include <waymark/boards/internal/x_junction.h>
#include <waymark/core/image_view.h>

namespace waymark::internal {

struct SaddleCandidate {
  // In the level's pixels: the response's peak, to a fraction of a pixel.
  Eigen::Vector2d position_px;
  XJunction junction;
};

// Candidates ordered by decreasing contrast, at most `max_candidates`. `min_contrast` is the
// X-junction contrast (grey levels) a corner needs; `ring_radius_px` the ring test's radius.
std::vector<SaddleCandidate> find_saddle_candidates(const GrayImageView& smoothed,
                                                    double min_contrast, double ring_radius_px,
                                                    int max_candidates);

}  // namespace waymark::internal
