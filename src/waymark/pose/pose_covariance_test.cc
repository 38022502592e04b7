#include <waymark/pose/pose_covariance.h>

#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include <waymark/core/error.h>

namespace waymark {
namespace {

Camera distorted_camera() {
  Distortion d;
  d.k1 = -0.3;
  d.k2 = 0.1;
  d.p1 = 2e-3;
  d.p2 = -1e-3;
  return Camera(800, 790, 330, 235, 640, 480, d);
}

const std::vector<Eigen::Vector3d> kSquare = {
    {-0.04, 0.04, 0}, {0.04, 0.04, 0}, {0.04, -0.04, 0}, {-0.04, -0.04, 0}};

TEST(PoseCovariance, JacobianMatchesOpenCvsAnalyticOne) {
  // At a rotation of zero, the left rotation vector and OpenCV's rvec coincide to first order,
  // so projectPoints' analytic derivatives (rvec, tvec columns) must equal ours.
  const Camera camera = distorted_camera();
  const Rigid3 pose(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0.1, -0.05, 0.6));
  const Eigen::MatrixXd ours = projection_jacobian(camera, pose, kSquare);
  std::vector<cv::Point3d> object;
  for (const auto& p : kSquare) object.emplace_back(p.x(), p.y(), p.z());
  std::vector<cv::Point2d> projected;
  cv::Mat jacobian;
  cv::projectPoints(object, cv::Vec3d(0, 0, 0), cv::Vec3d(0.1, -0.05, 0.6), camera.camera_matrix(),
                    camera.distortion_coefficients(), projected, jacobian);
  for (int r = 0; r < ours.rows(); ++r) {
    for (int c = 0; c < 6; ++c) {
      EXPECT_NEAR(ours(r, c), jacobian.at<double>(r, c), 1e-5 * (1 + std::abs(ours(r, c))))
          << "row " << r << " column " << c;
    }
  }
}

TEST(PoseCovariance, ScalesWithTheSquareOfSigma) {
  const Camera camera = distorted_camera();
  const Rigid3 pose = Rigid3::from_rpy_deg({160, 20, 30}, Eigen::Vector3d(0.05, 0.02, 0.7));
  const PoseCovariance one = pose_covariance(camera, pose, kSquare, 0.1);
  const PoseCovariance two = pose_covariance(camera, pose, kSquare, 0.2);
  EXPECT_LT((two - 4 * one).norm(), 1e-9 * two.norm());
  EXPECT_LT((one - one.transpose()).norm(), 1e-12 * one.norm());
  EXPECT_GT(one.ldlt().vectorD().minCoeff(), 0);
}

TEST(PoseCovariance, PoseErrorIsTheParameterisation) {
  // truth = (Exp(w) R, t + d) gives back (w, d).
  const Rigid3 estimate = Rigid3::from_rpy_deg({170, -10, 40}, Eigen::Vector3d(0.1, 0.2, 1.5));
  const Eigen::Vector3d w(0.01, -0.02, 0.005);
  const Eigen::Vector3d d(0.003, -0.001, 0.02);
  const Rigid3 truth(
      Eigen::Quaterniond(Eigen::AngleAxisd(w.norm(), w.normalized())) * estimate.rotation(),
      estimate.translation_m() + d);
  const PoseVector error = pose_error(estimate, truth);
  EXPECT_LT((error.head<3>() - w).norm(), 1e-12);
  EXPECT_LT((error.tail<3>() - d).norm(), 1e-12);
}

TEST(PoseCovariance, SigmaAlongTheRay) {
  PoseCovariance covariance = PoseCovariance::Zero();
  covariance.diagonal() << 1e-4, 4e-4, 9e-4, 1e-6, 4e-6, 9e-6;
  const Rigid3 ahead(Eigen::Quaterniond::Identity(), Eigen::Vector3d(0, 0, 2));
  const PoseSigma sigma = pose_sigma(covariance, ahead);
  EXPECT_NEAR(sigma.translation_mm.x(), 1, 1e-12);
  EXPECT_NEAR(sigma.translation_mm.z(), 3, 1e-12);
  EXPECT_NEAR(sigma.along_ray_mm, 3, 1e-12);
  EXPECT_NEAR(sigma.rotation_deg.y(), 0.02 * 180 / M_PI, 1e-12);
  const Rigid3 aside(Eigen::Quaterniond::Identity(), Eigen::Vector3d(2, 0, 0));
  EXPECT_NEAR(pose_sigma(covariance, aside).along_ray_mm, 1, 1e-12);
}

TEST(PoseCovariance, RejectsWhatFixesNoPose) {
  const Camera camera = distorted_camera();
  const Rigid3 pose = Rigid3::from_rpy_deg({180, 0, 0}, Eigen::Vector3d(0, 0, 1));
  EXPECT_THROW(pose_covariance(camera, pose, kSquare, 0), InvalidArgument);
  EXPECT_THROW(pose_covariance(camera, pose, {{0, 0, 0}, {0.01, 0, 0}, {0.02, 0, 0}}, 0.1),
               InvalidArgument);
  const Rigid3 behind = Rigid3::from_rpy_deg({180, 0, 0}, Eigen::Vector3d(0, 0, -1));
  EXPECT_THROW(pose_covariance(camera, behind, kSquare, 0.1), InvalidArgument);
}

}  // namespace
}  // namespace waymark
