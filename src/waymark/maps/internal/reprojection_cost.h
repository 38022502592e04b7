#pragma once
// The residuals of one observation in the map's bundle adjustment (maps/map_builder.h, step 3):
// the 4 corners of a marker, through map_from_marker and camera_from_map and the camera's
// distortion model, minus where they were detected, in pixels (8 residuals). Templated for
// Ceres' automatic differentiation.
//
// A pose block is 6 doubles: OpenCV's rotation vector (angle-axis, rad), then the translation
// (m), of the transform named a_from_b, so p_in_a = R(rvec) p_in_b + t.

#include <array>

#include <ceres/rotation.h>
#include <Eigen/Core>

#include <waymark/core/camera.h>

namespace waymark::internal {

constexpr int kPoseBlockSize = 6;
constexpr int kObservationResiduals = 8;

// p_in_a = a_from_b * p_in_b for a pose block a_from_b.
template <typename T>
void transform_point(const T* a_from_b, const T* p_in_b, T* p_in_a) {
  ceres::AngleAxisRotatePoint(a_from_b, p_in_b, p_in_a);
  for (int i = 0; i < 3; ++i) p_in_a[i] += a_from_b[3 + i];
}

class CornerReprojectionCost {
 public:
  CornerReprojectionCost(const Camera& camera,
                         const std::array<Eigen::Vector3d, 4>& corners_in_marker,
                         const std::array<Eigen::Vector2d, 4>& corners_px)
      : camera_(camera), corners_in_marker_(corners_in_marker), corners_px_(corners_px) {}

  template <typename T>
  bool operator()(const T* camera_from_map, const T* map_from_marker, T* residuals) const {
    for (int c = 0; c < 4; ++c) {
      const T in_marker[3] = {T(corners_in_marker_[c].x()), T(corners_in_marker_[c].y()),
                              T(corners_in_marker_[c].z())};
      T in_map[3];
      T in_camera[3];
      transform_point(map_from_marker, in_marker, in_map);
      transform_point(camera_from_map, in_map, in_camera);
      // Behind the camera there is no projection: the step that put it there is refused.
      if (!(in_camera[2] > T(0))) return false;
      const std::array<T, 2> distorted = distort_normalized_point(
          camera_.distortion(), T(in_camera[0] / in_camera[2]), T(in_camera[1] / in_camera[2]));
      residuals[2 * c] = camera_.fx_px() * distorted[0] + camera_.cx_px() - corners_px_[c].x();
      residuals[2 * c + 1] = camera_.fy_px() * distorted[1] + camera_.cy_px() - corners_px_[c].y();
    }
    return true;
  }

 private:
  Camera camera_;
  std::array<Eigen::Vector3d, 4> corners_in_marker_;
  std::array<Eigen::Vector2d, 4> corners_px_;
};

}  // namespace waymark::internal
