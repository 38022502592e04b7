#include <waymark/sim/charuco_calibration_views.h>

#include <cmath>
#include <string>

#include <waymark/boards/marker_board.h>
#include <waymark/core/error.h>
#include <waymark/core/units.h>
#include <waymark/sim/internal/view_geometry.h>
#include <waymark/sim/internal/view_randomness.h>
#include <waymark/sim/scene.h>

namespace waymark {
namespace {

using sim_internal::Draw;

constexpr double kInsideMarginPx = 3.0;
constexpr int kPlacementAttempts = 4000;

void require(bool ok, const std::string& message) {
  if (!ok) throw InvalidArgument("charuco calibration views: " + message);
}

struct Placement {
  Rigid3 camera_from_board;
  std::vector<std::optional<Eigen::Vector2d>> corners_px;
  int inside = 0;
};

Placement place(Draw& draw, const CharucoCalibrationViewSpec& spec,
                const std::vector<Eigen::Vector3d>& corners_in_board) {
  const Camera& camera = spec.camera;
  const double width_m = spec.board.squares_x * spec.board.square_m;
  const double fraction = draw.uniform(spec.min_width_fraction, spec.max_width_fraction);
  const double distance_m = camera.fx_px() * width_m / (fraction * camera.width_px());
  const Eigen::Vector2d centre_px(camera.width_px() * draw.uniform(0.1, 0.9),
                                  camera.height_px() * draw.uniform(0.1, 0.9));
  const Eigen::Vector3d ray = camera.ray(centre_px);
  const double tilt_rad = deg_to_rad(draw.uniform(spec.min_tilt_deg, spec.max_tilt_deg));
  Placement p;
  p.camera_from_board =
      Rigid3(sim_internal::facing_rotation(ray, deg_to_rad(draw.uniform(-40, 40)), tilt_rad,
                                           deg_to_rad(draw.uniform(0, 360))),
             ray * (distance_m / ray.z()));
  for (const Eigen::Vector3d& corner : corners_in_board) {
    const std::optional<Eigen::Vector2d> px = camera.project(p.camera_from_board * corner);
    const bool inside = px && px->x() >= kInsideMarginPx && px->y() >= kInsideMarginPx &&
                        px->x() <= camera.width_px() - 1 - kInsideMarginPx &&
                        px->y() <= camera.height_px() - 1 - kInsideMarginPx;
    p.corners_px.push_back(inside ? px : std::nullopt);
    p.inside += inside ? 1 : 0;
  }
  return p;
}

}  // namespace

void CharucoCalibrationViewSpec::validate() const {
  board.validate();
  require(min_width_fraction > 0 && min_width_fraction <= max_width_fraction,
          "width fractions must satisfy 0 < min <= max");
  require(min_tilt_deg >= 0 && min_tilt_deg <= max_tilt_deg && max_tilt_deg <= 70,
          "tilts must satisfy 0 <= min <= max <= 70 degrees");
  require(partial_chance >= 0 && partial_chance <= 1, "partial_chance must be in [0, 1]");
  require(min_visible_fraction > 0 && min_visible_fraction < 1,
          "min_visible_fraction must be in (0, 1)");
  require(blur_sigma_px >= 0 && noise_sigma_grey >= 0, "blur and noise must be >= 0");
  // The print rounds the square to whole pixels; the truth is only exact when it did not need to.
  const TargetPrint print = print_charuco_board(board);
  const MarkerCornersInBoard first = marker_corners_in_board(BoardSpec(board)).front();
  for (int k = 0; k < 4; ++k) {
    require((print.keypoints_in_target[k] - first[k]).norm() < 1e-9 * board.square_m,
            "the marker side " + std::to_string(board.marker_m) +
                " m does not print on whole "
                "pixels beside the square " +
                std::to_string(board.square_m) + " m; use a marker 0.75 or 0.5 of the square");
  }
}

CharucoCalibrationView random_charuco_calibration_view(const CharucoCalibrationViewSpec& spec,
                                                       std::uint64_t seed) {
  spec.validate();
  Draw draw(seed);
  const std::vector<Eigen::Vector3d> corners_in_board = charuco_corners_in_board(spec.board);
  const int all = static_cast<int>(corners_in_board.size());
  const bool partial = draw.chance(spec.partial_chance);
  const int least = partial ? static_cast<int>(std::ceil(spec.min_visible_fraction * all)) : all;
  const int most = partial ? all - 1 : all;
  std::optional<Placement> placement;
  for (int attempt = 0; attempt < kPlacementAttempts && !placement; ++attempt) {
    Placement p = place(draw, spec, corners_in_board);
    if (p.inside >= least && p.inside <= most) placement = std::move(p);
  }
  require(placement.has_value(), std::string("no ") + (partial ? "partial" : "whole") +
                                     " view of the board fits the image; change the width "
                                     "fractions or the board");
  Scene scene;
  scene.camera = spec.camera;
  scene.targets.push_back(
      {"charuco", print_charuco_board(spec.board), placement->camera_from_board});
  scene.background.grey = draw.uniform(60, 190);
  scene.blur.gaussian_sigma_px = spec.blur_sigma_px;
  scene.noise_sigma_grey = spec.noise_sigma_grey;

  CharucoCalibrationView view;
  view.rendered = render(scene, draw.bits());
  view.camera_from_board = placement->camera_from_board;
  view.corners_px = std::move(placement->corners_px);
  view.corners_in_image = placement->inside;
  view.partial = partial;
  return view;
}

}  // namespace waymark
