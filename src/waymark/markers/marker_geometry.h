#pragma once
// Where a marker's corners lie in its own frame (docs/ARCHITECTURE.md): origin at the centre of the
// printed square, x right, y up as printed, z out of the printed face; corners ordered top-left,
// top-right, bottom-right, bottom-left as printed.

#include <array>

#include <Eigen/Core>

#include <waymark/markers/family.h>

namespace waymark {

// The corners of the printed square of side `side_m` (metres; the marker size, family.h).
// Throws InvalidArgument unless side_m is positive and finite.
std::array<Eigen::Vector3d, 4> marker_corners_in_marker(double side_m);

// The corners of the family's detectable border square (family.h) for a marker whose printed
// square has side `side_m`: the points a detector's quad corners correspond to. Equal to
// marker_corners_in_marker() for ArUco and classic AprilTag; for apriltag_41h12 it is the central
// 5/9 of the side.
std::array<Eigen::Vector3d, 4> border_corners_in_marker(const MarkerFamily& family, double side_m);

// The side of the family's border square (family.h) for a printed square of side
// `printed_side_m`, and back: the one conversion between waymark's marker size and AprilTag 3's
// tag size (width_at_border), so specs, labels and pose code agree. The two are equal for ArUco
// and classic AprilTag; apriltag_41h12 printed 90 mm wide has a 50 mm border square. Metres both
// ways; throws InvalidArgument unless the side given is positive and finite.
double border_side_m(const MarkerFamily& family, double printed_side_m);
double printed_side_m(const MarkerFamily& family, double border_side_m);

}  // namespace waymark
