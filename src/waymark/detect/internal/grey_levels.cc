#include <waymark/detect/internal/grey_levels.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Cholesky>

namespace waymark::internal {
namespace {

// Directions of the searched step lines, over half a turn: 11.25 degrees apart, so the best of
// them is within 6 degrees of any shadow edge. The reference cells sit on rings around the grid,
// so the line is only known to about a cell where it crosses them anyway; cells right at the
// shadow edge straddle it and read as uncertain whatever the line.
constexpr int kStepDirections = 16;
// Least cells on either side of a step line.
constexpr int kMinCellsPerSide = 3;
// A step must cut the squared residuals of a plane fit by this factor.
constexpr double kMinResidualGain = 4;

double sum_squared_residuals(std::span<const LevelSample> samples, const LightStep* step,
                             const Eigen::Vector3d& plane, double step_grey) {
  double sum = 0;
  for (const LevelSample& s : samples) {
    double model = plane(0) + plane(1) * s.x + plane(2) * s.y;
    if (step && step->beyond(s.x, s.y)) model += step_grey;
    sum += (s.grey - model) * (s.grey - model);
  }
  return sum;
}

}  // namespace

bool fit_level(std::span<const LevelSample> samples, const LightStep* step, Eigen::Vector3d& plane,
               double& step_grey) {
  step_grey = 0;
  if (samples.empty()) return false;
  if (samples.size() < 6) {
    double sum = 0;
    for (const LevelSample& s : samples) sum += s.grey;
    plane = Eigen::Vector3d(sum / static_cast<double>(samples.size()), 0, 0);
    return true;
  }
  int beyond = 0;
  if (step) {
    for (const LevelSample& s : samples) beyond += step->beyond(s.x, s.y) ? 1 : 0;
  }
  const bool with_step = step && beyond >= kMinCellsPerSide &&
                         static_cast<int>(samples.size()) - beyond >= kMinCellsPerSide;
  Eigen::Matrix4d normal = Eigen::Matrix4d::Zero();
  Eigen::Vector4d rhs = Eigen::Vector4d::Zero();
  for (const LevelSample& s : samples) {
    const Eigen::Vector4d row(1, s.x, s.y, with_step && step->beyond(s.x, s.y) ? 1 : 0);
    normal += row * row.transpose();
    rhs += row * s.grey;
  }
  if (!with_step) normal(3, 3) = 1;  // the step term is then 0: keep the system regular
  const Eigen::LDLT<Eigen::Matrix4d> ldlt(normal);
  if (ldlt.info() != Eigen::Success) return false;
  const Eigen::Vector4d solution = ldlt.solve(rhs);
  if (!solution.allFinite()) return false;
  plane = solution.head<3>();
  step_grey = solution(3);
  return true;
}

LightStepSearch::LightStepSearch(std::span<const Eigen::Vector2d> positions)
    : positions_(positions.begin(), positions.end()) {
  const std::size_t n = positions_.size();
  for (int d = 0; d < kStepDirections; ++d) {
    const double angle = std::numbers::pi * d / kStepDirections;
    Direction direction;
    direction.normal = Eigen::Vector2d(std::cos(angle), std::sin(angle));
    std::vector<double> along(n);
    for (std::size_t i = 0; i < n; ++i) along[i] = direction.normal.dot(positions_[i]);
    direction.order.resize(n);
    for (std::size_t i = 0; i < n; ++i) direction.order[i] = static_cast<int>(i);
    std::stable_sort(direction.order.begin(), direction.order.end(), [&](int a, int b) {
      return along[static_cast<std::size_t>(a)] < along[static_cast<std::size_t>(b)];
    });
    for (const int i : direction.order)
      direction.along.push_back(along[static_cast<std::size_t>(i)]);
    directions_.push_back(std::move(direction));
  }
}

std::optional<LightStep> LightStepSearch::find(std::span<const LevelSample> whites,
                                               double min_step_grey) const {
  if (whites.size() != positions_.size()) {
    throw std::logic_error("LightStepSearch::find: " + std::to_string(whites.size()) +
                           " cells given for " + std::to_string(positions_.size()) + " positions");
  }
  const int n = static_cast<int>(whites.size());
  if (n < 8) return std::nullopt;
  Eigen::Vector3d plane;
  double unused = 0;
  if (!fit_level(whites, nullptr, plane, unused)) return std::nullopt;
  const double plane_residuals = sum_squared_residuals(whites, nullptr, plane, 0);
  // Residuals of a quarter of the step would be the least a step leaves on a plane fit.
  if (plane_residuals < n * (0.25 * min_step_grey) * (0.25 * min_step_grey)) return std::nullopt;

  // Best split into two constant groups: per direction, every split of the cells sorted along it
  // scored from prefix sums.
  double total = 0;
  double total_squares = 0;
  for (const LevelSample& s : whites) {
    total += s.grey;
    total_squares += s.grey * s.grey;
  }
  double best_residuals = plane_residuals;
  std::optional<LightStep> best;
  for (const Direction& direction : directions_) {
    double sum = 0;
    double squares = 0;
    for (int k = 1; k < n; ++k) {
      const double grey =
          whites[static_cast<std::size_t>(direction.order[static_cast<std::size_t>(k - 1)])].grey;
      sum += grey;
      squares += grey * grey;
      if (k < kMinCellsPerSide || n - k < kMinCellsPerSide) continue;
      const double before = direction.along[static_cast<std::size_t>(k - 1)];
      const double after = direction.along[static_cast<std::size_t>(k)];
      if (after - before < 1e-6) continue;
      const double residuals = (squares - sum * sum / k) +
                               (total_squares - squares - (total - sum) * (total - sum) / (n - k));
      if (residuals < best_residuals) {
        best_residuals = residuals;
        best = LightStep{direction.normal, 0.5 * (before + after)};
      }
    }
  }
  if (!best) return std::nullopt;
  double step_grey = 0;
  if (!fit_level(whites, &*best, plane, step_grey)) return std::nullopt;
  if (std::abs(step_grey) < min_step_grey) return std::nullopt;
  if (kMinResidualGain * sum_squared_residuals(whites, &*best, plane, step_grey) >
      plane_residuals) {
    return std::nullopt;
  }
  return best;
}

}  // namespace waymark::internal
