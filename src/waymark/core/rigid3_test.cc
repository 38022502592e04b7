#include <waymark/core/rigid3.h>

#include <numbers>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include <waymark/core/error.h>

namespace waymark {
namespace {

Rigid3 random_transform(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  const Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return Rigid3(q.normalized(), Eigen::Vector3d(n(rng), n(rng), n(rng)));
}

void expect_near(const Rigid3& a, const Rigid3& b, double tol) {
  EXPECT_LT(rotation_angle_between_rad(a, b), tol);
  EXPECT_LT((a.translation_m() - b.translation_m()).norm(), tol);
}

TEST(Rigid3, ComposeMapsPointsThroughTheChain) {
  std::mt19937 rng(11);
  const Rigid3 a_from_b = random_transform(rng);
  const Rigid3 b_from_c = random_transform(rng);
  const Eigen::Vector3d p_in_c(0.3, -1.2, 2.0);
  const Eigen::Vector3d expected = a_from_b * (b_from_c * p_in_c);
  EXPECT_LT(((a_from_b * b_from_c) * p_in_c - expected).norm(), 1e-12);
}

TEST(Rigid3, InverseUndoes) {
  std::mt19937 rng(12);
  for (int i = 0; i < 20; ++i) {
    const Rigid3 t = random_transform(rng);
    expect_near(t * t.inverse(), Rigid3(), 1e-12);
    expect_near(t.inverse() * t, Rigid3(), 1e-12);
  }
}

TEST(Rigid3, RvecMatchesOpenCvRodrigues) {
  std::mt19937 rng(13);
  for (int i = 0; i < 20; ++i) {
    const Rigid3 t = random_transform(rng);
    const Eigen::Vector3d rvec = t.rvec();
    cv::Mat r;
    cv::Rodrigues(cv::Vec3d(rvec.x(), rvec.y(), rvec.z()), r);
    const Eigen::Matrix3d expected = t.rotation_matrix();
    for (int row = 0; row < 3; ++row) {
      for (int col = 0; col < 3; ++col)
        EXPECT_NEAR(r.at<double>(row, col), expected(row, col), 1e-12);
    }
    expect_near(Rigid3::from_rvec_tvec(rvec, t.translation_m()), t, 1e-12);
  }
}

TEST(Rigid3, RpyRoundTripAndAxisMeaning) {
  // Yaw alone turns x toward y about z.
  const Rigid3 yaw90 = Rigid3::from_rpy_deg({0, 0, 90}, Eigen::Vector3d::Zero());
  EXPECT_LT((yaw90 * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 1e-12);
  // Roll alone turns y toward z about x.
  const Rigid3 roll90 = Rigid3::from_rpy_deg({90, 0, 0}, Eigen::Vector3d::Zero());
  EXPECT_LT((roll90 * Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
  const Eigen::Vector3d rpy(10, -35, 120);
  const Rigid3 t = Rigid3::from_rpy_deg(rpy, Eigen::Vector3d(1, 2, 3));
  EXPECT_LT((t.rpy_deg() - rpy).norm(), 1e-9);
}

TEST(Rigid3, RpyAtGimbalLockStillReproducesTheRotation) {
  const Rigid3 t = Rigid3::from_rpy_deg({30, 90, 10}, Eigen::Vector3d::Zero());
  const Rigid3 back = Rigid3::from_rpy_deg(t.rpy_deg(), Eigen::Vector3d::Zero());
  expect_near(back, t, 1e-6);
}

TEST(Rigid3, QuaternionHasNonNegativeW) {
  const Rigid3 t(Eigen::Quaterniond(-0.5, 0.5, 0.5, 0.5), Eigen::Vector3d::Zero());
  const Eigen::Vector4d q = t.quaternion_wxyz();
  EXPECT_NEAR(q[0], 0.5, 1e-12);
  EXPECT_NEAR(q[1], -0.5, 1e-12);
}

TEST(Rigid3, Matrix4RoundTripAndRejectsNonRigid) {
  std::mt19937 rng(14);
  const Rigid3 t = random_transform(rng);
  expect_near(Rigid3::from_matrix4(t.matrix4()), t, 1e-12);
  Eigen::Matrix4d scaled = t.matrix4();
  scaled.topLeftCorner<3, 3>() *= 2.0;
  EXPECT_THROW(Rigid3::from_matrix4(scaled), InvalidArgument);
  Eigen::Matrix4d bad_row = t.matrix4();
  bad_row(3, 0) = 1;
  EXPECT_THROW(Rigid3::from_matrix4(bad_row), InvalidArgument);
}

}  // namespace
}  // namespace waymark
