#pragma once
// Rigid transforms in 3-D, named for what they map: `camera_from_board` takes a point given in
// the board frame into the camera frame (p_in_camera = camera_from_board * p_in_board), so
// chains read naturally: world_from_robot = world_from_target * target_from_camera *
// camera_from_robot. Units are metres and radians.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace waymark {

class Rigid3 {
 public:
  // The identity.
  Rigid3() = default;
  Rigid3(const Eigen::Quaterniond& rotation, const Eigen::Vector3d& translation_m);

  // OpenCV's solvePnP output: rvec is the axis-angle rotation vector (axis * angle in rad).
  static Rigid3 from_rvec_tvec(const Eigen::Vector3d& rvec, const Eigen::Vector3d& tvec_m);
  // 4x4 homogeneous matrix [R t; 0 1]; R is re-orthonormalised, the last row is checked.
  static Rigid3 from_matrix4(const Eigen::Matrix4d& matrix);
  // Roll about x, pitch about y, yaw about z, applied as R = Rz(yaw) Ry(pitch) Rx(roll) (ZYX).
  static Rigid3 from_rpy_deg(const Eigen::Vector3d& roll_pitch_yaw_deg,
                             const Eigen::Vector3d& translation_m);

  const Eigen::Quaterniond& rotation() const { return rotation_; }
  const Eigen::Vector3d& translation_m() const { return translation_m_; }
  Eigen::Matrix3d rotation_matrix() const { return rotation_.toRotationMatrix(); }

  Eigen::Vector3d rvec() const;
  // (w, x, y, z) with w >= 0, so the same rotation always prints the same way.
  Eigen::Vector4d quaternion_wxyz() const;
  // (roll, pitch, yaw) in degrees for R = Rz(yaw) Ry(pitch) Rx(roll); pitch in [-90, 90].
  Eigen::Vector3d rpy_deg() const;
  Eigen::Matrix4d matrix4() const;

  Rigid3 inverse() const;
  Rigid3 operator*(const Rigid3& b_from_c) const;
  Eigen::Vector3d operator*(const Eigen::Vector3d& point_in_b) const;

 private:
  Eigen::Quaterniond rotation_ = Eigen::Quaterniond::Identity();
  Eigen::Vector3d translation_m_ = Eigen::Vector3d::Zero();
};

// The angle in radians of the rotation that takes a to b.
double rotation_angle_between_rad(const Rigid3& a, const Rigid3& b);

}  // namespace waymark
