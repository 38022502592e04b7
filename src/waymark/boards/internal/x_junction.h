#pragma once
// Tells a checkerboard X-junction (four quadrants, opposite ones of the same colour) from an
// L-corner, an edge, a line or a blob, by sampling a ring around the point (in the spirit of
// the ChESS detector, Bennett & Lasenby, "ChESS - Quick and robust detection of chess-board
// features", CVIU 2014). A straight line through an X-junction stays in two opposite, equally
// coloured quadrants, so the ring changes colour exactly four times and repeats after half a
// turn, however the board is rotated or foreshortened; an L-corner or an edge changes colour
// only twice, and a thin line crossing the centre has the line's colour at the centre instead
// of the mid grey of a saddle point.

#include <optional>

#include <Eigen/Core>

#include <waymark/core/image_view.h>

namespace waymark::internal {

struct XJunction {
  // Mean of the bright ring samples minus mean of the dark ones, grey levels.
  double contrast = 0;
  // Unit vector (cos 2t, sin 2t), t = direction of the bright diagonal. Grid neighbours of a
  // checkerboard corner have their bright diagonal turned by about 90 deg, so their polarities
  // point roughly opposite (negative dot product); diagonal neighbours agree.
  Eigen::Vector2d polarity = Eigen::Vector2d::Zero();
};

// Samples 16 points on a circle of `radius_px` around `centre`; nullopt unless they form an
// X-junction whose contrast is at least `min_contrast` grey levels (or the ring leaves the image).
std::optional<XJunction> classify_x_junction(const GrayImageView& image,
                                             const Eigen::Vector2d& centre, double radius_px,
                                             double min_contrast);

// The same ring's contrast (bright mean minus dark mean, grey levels) without the shape tests;
// 0 when the ring leaves the image.
double ring_contrast(const GrayImageView& image, const Eigen::Vector2d& centre, double radius_px);

}  // namespace waymark::internal
