#pragma once
// The black and white levels of a marker's cells, as the light falling on it makes them: a smooth
// gradient (a plane over the grid) and, where a shadow edge crosses the marker, a step along a
// straight line. Fitted to the cells whose colour is known (border, quiet zone), they give the
// threshold for the data cells and the levels the grid check normalises its profiles with.

#include <optional>
#include <span>
#include <vector>

#include <Eigen/Core>

namespace waymark::internal {

// A straight line across the grid (grid coordinates, cells) where the light changes by a step.
struct LightStep {
  Eigen::Vector2d normal = Eigen::Vector2d::UnitX();  // unit
  double offset = 0;

  // Whether (x, y) lies on the side the normal points to (where the step is added).
  bool beyond(double x, double y) const { return normal.x() * x + normal.y() * y > offset; }
};

// Black and white levels over the grid: planes a + b x + c y in grid coordinates, plus, with a
// light step, black_step / white_step beyond its line.
struct GreyLevels {
  Eigen::Vector3d black = Eigen::Vector3d::Zero();
  Eigen::Vector3d white = Eigen::Vector3d::Zero();
  std::optional<LightStep> step;
  double black_step = 0;
  double white_step = 0;

  double black_at(double x, double y) const {
    return black(0) + black(1) * x + black(2) * y + (step && step->beyond(x, y) ? black_step : 0);
  }
  double white_at(double x, double y) const {
    return white(0) + white(1) * x + white(2) * y + (step && step->beyond(x, y) ? white_step : 0);
  }
  double threshold(double x, double y) const { return 0.5 * (black_at(x, y) + white_at(x, y)); }
};

// One cell of known colour: its centre in grid coordinates and its sampled grey.
struct LevelSample {
  double x = 0;
  double y = 0;
  double grey = 0;
};

// grey = plane(x, y) [+ step_grey beyond `step`] by least squares over `samples`. Fewer than six
// samples give a constant (plane(1) = plane(2) = 0); fewer than three on either side of the step
// give no step (step_grey = 0). false when no sample is given or the fit is degenerate.
bool fit_level(std::span<const LevelSample> samples, const LightStep* step, Eigen::Vector3d& plane,
               double& step_grey);

// The search for a shadow edge across cells at fixed grid positions (a family's white reference
// cells). The cells' order along each searched direction depends on their positions only, so it
// is sorted once here rather than for every marker read (that sorting was over half the search).
class LightStepSearch {
 public:
  LightStepSearch() = default;
  explicit LightStepSearch(std::span<const Eigen::Vector2d> positions);

  // The shadow edge across `whites` (the cells that are white when lit alike, at the positions
  // given to the constructor and in their order; throws std::logic_error otherwise), if any: the
  // straight line that best splits them into two groups of constant grey (searched over 16
  // directions and every split between neighbouring cells, at least three cells a side), kept
  // only when a plane plus a step there fits the cells at least four times better (in squared
  // residuals) than a plane alone and the step is at least `min_step_grey`. A gradient alone does
  // not pass: a plane already fits it. nullopt for fewer than eight cells or cells a plane fits
  // to within a quarter of min_step_grey (root mean square), which skips the search on evenly lit
  // markers.
  std::optional<LightStep> find(std::span<const LevelSample> whites, double min_step_grey) const;

 private:
  struct Direction {
    Eigen::Vector2d normal;
    std::vector<int> order;     // the cells sorted along the normal
    std::vector<double> along;  // their positions along it, in that order
  };
  std::vector<Eigen::Vector2d> positions_;
  std::vector<Direction> directions_;
};

}  // namespace waymark::internal
