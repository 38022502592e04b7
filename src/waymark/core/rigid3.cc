#include <waymark/core/rigid3.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/SVD>

#include <waymark/core/error.h>

namespace waymark {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

}  // namespace

Rigid3::Rigid3(const Eigen::Quaterniond& rotation, const Eigen::Vector3d& translation_m)
    : rotation_(rotation.normalized()), translation_m_(translation_m) {}

Rigid3 Rigid3::from_rvec_tvec(const Eigen::Vector3d& rvec, const Eigen::Vector3d& tvec_m) {
  const double angle = rvec.norm();
  if (angle < 1e-12) {
    // Near zero the axis is undefined; first order is exact enough at this size.
    Eigen::Quaterniond q(1.0, rvec.x() / 2, rvec.y() / 2, rvec.z() / 2);
    return Rigid3(q, tvec_m);
  }
  return Rigid3(Eigen::Quaterniond(Eigen::AngleAxisd(angle, rvec / angle)), tvec_m);
}

Rigid3 Rigid3::from_matrix4(const Eigen::Matrix4d& matrix) {
  const Eigen::RowVector4d last = matrix.row(3);
  if ((last - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 1e-9) {
    throw InvalidArgument("a rigid transform's 4x4 matrix must end with the row [0 0 0 1]");
  }
  const Eigen::Matrix3d m = matrix.topLeftCorner<3, 3>();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d r = svd.matrixU() * svd.matrixV().transpose();
  if (r.determinant() < 0 || (m - r).cwiseAbs().maxCoeff() > 1e-3) {
    throw InvalidArgument("the 3x3 part of a rigid transform's matrix is not a rotation");
  }
  return Rigid3(Eigen::Quaterniond(r), matrix.topRightCorner<3, 1>());
}

Rigid3 Rigid3::from_rpy_deg(const Eigen::Vector3d& roll_pitch_yaw_deg,
                            const Eigen::Vector3d& translation_m) {
  const Eigen::Vector3d rad = roll_pitch_yaw_deg / kDegPerRad;
  const Eigen::Quaterniond q = Eigen::AngleAxisd(rad.z(), Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(rad.y(), Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(rad.x(), Eigen::Vector3d::UnitX());
  return Rigid3(q, translation_m);
}

Eigen::Vector3d Rigid3::rvec() const {
  Eigen::AngleAxisd aa(rotation_);
  double angle = aa.angle();
  Eigen::Vector3d axis = aa.axis();
  if (angle > std::numbers::pi) {  // keep the shortest rotation, |rvec| <= pi
    angle = 2 * std::numbers::pi - angle;
    axis = -axis;
  }
  return axis * angle;
}

Eigen::Vector4d Rigid3::quaternion_wxyz() const {
  Eigen::Vector4d q(rotation_.w(), rotation_.x(), rotation_.y(), rotation_.z());
  return q.x() < 0 ? Eigen::Vector4d(-q) : q;
}

Eigen::Vector3d Rigid3::rpy_deg() const {
  const Eigen::Matrix3d r = rotation_matrix();
  // R = Rz(yaw) Ry(pitch) Rx(roll): r(2,0) = -sin(pitch).
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  double roll = 0;
  double yaw = 0;
  if (std::abs(r(2, 0)) < 1 - 1e-12) {
    roll = std::atan2(r(2, 1), r(2, 2));
    yaw = std::atan2(r(1, 0), r(0, 0));
  } else {
    // Gimbal lock: only roll - yaw (or roll + yaw) is defined; put it all in yaw.
    yaw = std::atan2(-r(0, 1), r(1, 1));
  }
  return Eigen::Vector3d(roll, pitch, yaw) * kDegPerRad;
}

Eigen::Matrix4d Rigid3::matrix4() const {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = rotation_matrix();
  m.topRightCorner<3, 1>() = translation_m_;
  return m;
}

Rigid3 Rigid3::inverse() const {
  const Eigen::Quaterniond inv = rotation_.conjugate();
  return Rigid3(inv, -(inv * translation_m_));
}

Rigid3 Rigid3::operator*(const Rigid3& b_from_c) const {
  return Rigid3(rotation_ * b_from_c.rotation_,
                rotation_ * b_from_c.translation_m_ + translation_m_);
}

Eigen::Vector3d Rigid3::operator*(const Eigen::Vector3d& point_in_b) const {
  return rotation_ * point_in_b + translation_m_;
}

double rotation_angle_between_rad(const Rigid3& a, const Rigid3& b) {
  return a.rotation().angularDistance(b.rotation());
}

}  // namespace waymark
