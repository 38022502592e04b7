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
  Homography() = default;  // the identity
  // The homography of `matrix` (any non-zero scale).
  explicit Homography(const Eigen::Matrix3d& matrix) : matrix_(matrix) {}

  // The homography taking each `from[k]` to `to[k]`; nullopt for a degenerate configuration.
  // (h33 = 1, the 8x8 linear system of the correspondences.)
  static std::optional<Homography> from_points(const std::array<Eigen::Vector2d, 4>& from,
                                               const std::array<Eigen::Vector2d, 4>& to);

  // The image of `p`; a point on the homography's line at infinity gives non-finite values.
  Eigen::Vector2d map(const Eigen::Vector2d& p) const {
    const Eigen::Vector3d q = matrix_ * Eigen::Vector3d(p.x(), p.y(), 1.0);
    return q.head<2>() / q.z();
  }

  // The images of the corners of the square [0, side]^2 in the order (0, 0), (side, 0),
  // (side, side), (0, side): a marker's printed square as the detector reports it, clockwise on
  // screen from the top-left as sampled, when the homography maps a grid of `side` cells.
  std::array<Eigen::Vector2d, 4> map_square(double side) const {
    return {map(Eigen::Vector2d(0, 0)), map(Eigen::Vector2d(side, 0)),
            map(Eigen::Vector2d(side, side)), map(Eigen::Vector2d(0, side))};
  }

  const Eigen::Matrix3d& matrix() const { return matrix_; }

 private:
  Eigen::Matrix3d matrix_ = Eigen::Matrix3d::Identity();
};

}  // namespace waymark
