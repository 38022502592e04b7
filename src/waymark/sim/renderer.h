#pragma once
// The synthetic renderer: draws a Scene (sim/scene.h) into an 8-bit grayscale image and gives
// the exact ground truth of every target keypoint.
//
// Geometry is exact by construction. Each output pixel is the mean of the scene over its square
// (a box filter): computed exactly where one target is seen, else by regular sub-grid sampling
// (Scene::supersample documents when and how). Both follow the camera's own model backwards:
// the pixel's corners -> undistorted normalised rays (the inverse of Camera::distort_normalized,
// refined to < 1e-6 px at every pixel corner; inside a pixel the normalised plane is
// interpolated bilinearly, which departs from the lens by < 1e-3 px for any lens a
// calibration produces and not at all for a pinhole) -> the target's plane -> target-frame
// (x, y) -> the print's pixels, taken as the flat squares they are (nearest-neighbour), so a
// printed edge stays exactly where it lies on the target. Targets are opaque and the nearest
// one wins; back faces are not drawn. The ground truth is Camera::project(camera_from_target *
// keypoint), the same model forwards, so a detector measured against it sees no renderer bias.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include <waymark/core/rigid3.h>
#include <waymark/sim/scene.h>

namespace waymark {

struct TargetTruth {
  std::string name;
  Rigid3 camera_from_target;
  // Camera::project(camera_from_target * keypoint) for each of print.keypoints_in_target, in
  // order. A keypoint at or behind the camera's plane has no projection and is NaN here.
  std::vector<Eigen::Vector2d> keypoints_px;
  // True when the keypoint is in front of the camera, on the pixel area of the image
  // ([-0.5, W - 0.5) x [-0.5, H - 0.5)), on a target whose printed face the camera sees,
  // not behind a nearer target and not inside an occluder.
  std::vector<bool> keypoint_visible;
};

struct RenderedImage {
  cv::Mat gray;                    // CV_8UC1, camera.width_px() x camera.height_px()
  std::vector<TargetTruth> truth;  // one per scene target, in the scene's order
};

// Renders `scene` (validated first: throws InvalidArgument for a bad one). The same scene and
// seed give the same image byte for byte on every run; the seed drives the sensor noise only
// (the texture background has its own seed, Background::texture_seed).
RenderedImage render(const Scene& scene, std::uint64_t seed);

}  // namespace waymark
