#include <waymark/maps/internal/map_bundle_adjustment.h>

#include <array>
#include <cmath>
#include <memory>

#include <ceres/ceres.h>

#include <waymark/maps/internal/reprojection_cost.h>

namespace waymark::internal {
namespace {

using PoseBlock = std::array<double, kPoseBlockSize>;

PoseBlock to_block(const Rigid3& pose) {
  const Eigen::Vector3d r = pose.rvec();
  const Eigen::Vector3d& t = pose.translation_m();
  return {r.x(), r.y(), r.z(), t.x(), t.y(), t.z()};
}

Rigid3 from_block(const PoseBlock& b) {
  return Rigid3::from_rvec_tvec({b[0], b[1], b[2]}, {b[3], b[4], b[5]});
}

// A block per posed view and per usable marker (unused ones stay out of the problem).
struct Blocks {
  std::vector<PoseBlock> views;
  std::vector<PoseBlock> markers;
};

Blocks initial_blocks(const BuildProblem& problem) {
  Blocks blocks;
  for (const BuildView& v : problem.views) blocks.views.push_back(to_block(v.camera_from_map));
  for (const BuildMarker& m : problem.markers)
    blocks.markers.push_back(to_block(m.map_from_marker));
  return blocks;
}

void add_observations(const BuildProblem& problem, double huber_px, Blocks& blocks,
                      ceres::Problem& solver_problem) {
  // Ceres' Huber loss acts on the squared norm of the whole block of 8 residuals.
  const double block_scale_px = huber_px * std::sqrt(double(kObservationResiduals));
  for (const BuildObservation& o : problem.observations) {
    if (!problem.in_use(o)) continue;
    auto* cost =
        new ceres::AutoDiffCostFunction<CornerReprojectionCost, kObservationResiduals,
                                        kPoseBlockSize, kPoseBlockSize>(new CornerReprojectionCost(
            problem.camera, problem.markers[o.marker].corners_in_marker, o.corners_px));
    solver_problem.AddResidualBlock(cost, new ceres::HuberLoss(block_scale_px),
                                    blocks.views[o.view].data(), blocks.markers[o.marker].data());
  }
  if (solver_problem.HasParameterBlock(blocks.markers[problem.anchor].data())) {
    solver_problem.SetParameterBlockConstant(blocks.markers[problem.anchor].data());
  }
}

std::vector<Eigen::Matrix3d> position_covariances(const BuildProblem& problem, Blocks& blocks,
                                                  ceres::Problem& solver_problem) {
  ceres::Covariance::Options options;
  // A few hundred parameters: the dense SVD is quick, and says so rather than failing when
  // the problem is rank deficient.
  options.algorithm_type = ceres::DENSE_SVD;
  options.null_space_rank = -1;
  ceres::Covariance covariance(options);
  std::vector<std::pair<const double*, const double*>> wanted;
  for (std::size_t i = 0; i < problem.markers.size(); ++i) {
    const double* block = blocks.markers[i].data();
    if (i != problem.anchor && solver_problem.HasParameterBlock(block)) {
      wanted.emplace_back(block, block);
    }
  }
  if (!covariance.Compute(wanted, &solver_problem)) return {};
  std::vector<Eigen::Matrix3d> result(problem.markers.size(), Eigen::Matrix3d::Zero());
  for (std::size_t i = 0; i < problem.markers.size(); ++i) {
    const double* block = blocks.markers[i].data();
    if (i == problem.anchor || !solver_problem.HasParameterBlock(block)) continue;
    Eigen::Matrix<double, kPoseBlockSize, kPoseBlockSize, Eigen::RowMajor> full;
    covariance.GetCovarianceBlock(block, block, full.data());
    result[i] = full.bottomRightCorner<3, 3>();  // the translation: the centre in the map
  }
  return result;
}

}  // namespace

MapAdjustment adjust_map(BuildProblem& problem, double huber_px, bool with_covariance) {
  Blocks blocks = initial_blocks(problem);
  ceres::Problem solver_problem;
  add_observations(problem, huber_px, blocks, solver_problem);
  ceres::Solver::Options options;
  // Views and markers form a bundle-adjustment structure; the Schur complement eliminates the
  // views (more of them than markers) and leaves a small dense system in the markers.
  options.linear_solver_type = ceres::DENSE_SCHUR;
  options.max_num_iterations = 100;
  options.function_tolerance = 1e-12;
  options.parameter_tolerance = 1e-12;
  options.logging_type = ceres::SILENT;
  options.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &solver_problem, &summary);

  MapAdjustment result;
  for (std::size_t v = 0; v < problem.views.size(); ++v) {
    if (problem.views[v].posed) problem.views[v].camera_from_map = from_block(blocks.views[v]);
  }
  for (std::size_t i = 0; i < problem.markers.size(); ++i) {
    BuildMarker& m = problem.markers[i];
    if (m.placed && !m.left_out && i != problem.anchor) {
      m.map_from_marker = from_block(blocks.markers[i]);
    }
  }
  if (with_covariance) {
    result.position_covariance_m2_per_px2 = position_covariances(problem, blocks, solver_problem);
  }
  return result;
}

}  // namespace waymark::internal
