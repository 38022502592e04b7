#pragma once
// A plane-to-plane homography from four point correspondences: how a planar target's own
// coordinates map into the image (a marker's cells when it is sampled, a reversed border's inner
// square mapped out to the printed square, a rendered quad's interior).

#include <array>
#include <optional>

#include <Eigen/Core>

namespace waymark {

class Homography {
 public:
  // The homography taking each `from[k]` to `to[k]`; nullopt for a degenerate configuration.
  // (h33 = 1, the 8x8 linear system of the correspondences.)
  static std::optional<Homography> from_points(const std::array<Eigen::Vector2d, 4>& from,
                                               const std::array<Eigen::Vector2d, 4>& to);

  // The image of `p`; a point on the homography's line at infinity gives non-finite values.
  Eigen::Vector2d map(const Eigen::Vector2d& p) const {
    const Eigen::Vector3d q = matrix_ * Eigen::Vector3d(p.x(), p.y(), 1.0);
    return q.head<2>() / q.z();
  }

  const Eigen::Matrix3d& matrix() const { return matrix_; }

 private:
  Eigen::Matrix3d matrix_ = Eigen::Matrix3d::Identity();
};

}  // namespace waymark
