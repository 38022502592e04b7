#pragma once
// A scene target reduced to what the renderer's inner loop needs: one homography from the
// camera's normalised image plane to the print's pixel grid, and the print itself.

#include <cmath>
#include <cstdint>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include <waymark/sim/scene.h>

namespace waymark::sim_internal {

class PlacedTarget {
 public:
  explicit PlacedTarget(const SceneTarget& target);

  // False when the camera is behind the printed face (or in its plane): nothing is drawn.
  bool front_facing() const { return front_facing_; }

  // Where the ray through normalised image point `n` meets the print. Returns false when it
  // misses the print, hits the plane behind the camera or the face is turned away; else sets
  // the print's grey there and 1 / depth (the camera-frame z of the hit, m), larger = nearer.
  bool hit(const Eigen::Vector2d& n, float& grey, double& inverse_depth) const {
    if (!front_facing_) return false;
    const Eigen::Vector3d h = print_from_normalized_ * Eigen::Vector3d(n.x(), n.y(), 1.0);
    if (!(h.z() > 0)) return false;
    const double c = std::floor(h.x() / h.z());
    const double r = std::floor(h.y() / h.z());
    if (!(c >= 0 && c < cols_ && r >= 0 && r < rows_)) return false;
    grey = texture_[static_cast<int>(r) * stride_ + static_cast<int>(c)];
    inverse_depth = h.z();
    return true;
  }

  // The homography taking (x/z, y/z, 1) to (col, row, 1) / depth in the print's pixel grid,
  // col and row continuous with pixel (c, r) covering [c, c + 1) x [r, r + 1); and its
  // inverse, which takes (col, row, 1) to the camera-frame point (x, y, z) there.
  const Eigen::Matrix3d& print_from_normalized() const { return print_from_normalized_; }
  const Eigen::Matrix3d& camera_from_print() const { return camera_from_print_; }
  float grey(int col, int row) const { return texture_[row * stride_ + col]; }
  int cols() const { return cols_; }
  int rows() const { return rows_; }

 private:
  Eigen::Matrix3d print_from_normalized_;
  Eigen::Matrix3d camera_from_print_;
  bool front_facing_;
  const std::uint8_t* texture_;
  std::ptrdiff_t stride_;
  int cols_;
  int rows_;
};

}  // namespace waymark::sim_internal
