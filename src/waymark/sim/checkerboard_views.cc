#include <waymark/sim/checkerboard_views.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <string>

#include <waymark/core/camera.h>
#include <waymark/core/error.h>
#include <waymark/core/plane_geometry.h>
#include <waymark/core/rigid3.h>
#include <waymark/core/units.h>
#include <waymark/sim/internal/view_randomness.h>

namespace waymark {
namespace {

using sim_internal::Draw;

constexpr int kPrintPxPerSquare = 10;  // texture resolution; nearest sampling keeps edges exact
constexpr int kPosesPerDistance = 50;  // placements tried before a new distance/tilt is drawn

// Board facing the camera (its z toward the camera, its y up in the image), then turned in its
// plane by `spin` and tilted by `tilt` about an axis in its plane at angle `axis`.
Eigen::Quaterniond board_rotation(double spin_rad, double tilt_rad, double axis_rad) {
  const Eigen::Quaterniond facing(Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()));
  const Eigen::Vector3d tilt_axis(std::cos(axis_rad), std::sin(axis_rad), 0);
  return facing * Eigen::AngleAxisd(tilt_rad, tilt_axis) *
         Eigen::AngleAxisd(spin_rad, Eigen::Vector3d::UnitZ());
}

bool checkered_area_in_view(const Camera& camera, const Checkerboard& board,
                            const Rigid3& camera_from_board) {
  const double half_w = 0.5 * (board.grid().cols + 1) * board.square_m();
  const double half_h = 0.5 * (board.grid().rows + 1) * board.square_m();
  for (const Eigen::Vector3d& corner :
       {Eigen::Vector3d(-half_w, -half_h, 0), Eigen::Vector3d(half_w, -half_h, 0),
        Eigen::Vector3d(half_w, half_h, 0), Eigen::Vector3d(-half_w, half_h, 0)}) {
    const std::optional<Eigen::Vector2d> px = camera.project(camera_from_board * corner);
    if (!px || px->x() < 0 || px->y() < 0 || px->x() > camera.width_px() - 1 ||
        px->y() > camera.height_px() - 1) {
      return false;
    }
  }
  return true;
}

struct Placement {
  Rigid3 camera_from_board;
  double distance_m = 0;
  double tilt_deg = 0;
};

Placement draw_placement(Draw& draw, const CheckerboardViewSpec& spec, const Camera& camera,
                         const Checkerboard& board) {
  while (true) {
    const double distance_m =
        std::exp(draw.uniform(std::log(spec.min_distance_m), std::log(spec.max_distance_m)));
    const double tilt_deg = draw.uniform(0, spec.max_tilt_deg);
    for (int attempt = 0; attempt < kPosesPerDistance; ++attempt) {
      const Eigen::Vector2d centre_px(draw.uniform(0, camera.width_px() - 1),
                                      draw.uniform(0, camera.height_px() - 1));
      const Eigen::Vector3d ray = camera.ray(centre_px);
      const Eigen::Quaterniond rotation = board_rotation(
          deg_to_rad(draw.uniform(0, 360)), deg_to_rad(tilt_deg), deg_to_rad(draw.uniform(0, 360)));
      const Rigid3 camera_from_board(rotation, ray * (distance_m / ray.z()));
      if (checkered_area_in_view(camera, board, camera_from_board)) {
        return {camera_from_board, distance_m, tilt_deg};
      }
    }
  }
}

Camera view_camera(const CheckerboardViewSpec& spec) {
  return Camera::from_horizontal_fov_deg(spec.horizontal_fov_deg, spec.width_px, spec.height_px);
}

void apply_conditions(Draw& draw, const CheckerboardViewSpec& spec, Scene& scene) {
  if (spec.conditions == CheckerboardViewSpec::Conditions::kClean) {
    scene.noise_sigma_grey = spec.noise_sigma_grey;
    return;
  }
  draw_varied_conditions(draw, spec.width_px, spec.height_px, scene);
}

}  // namespace

void CheckerboardViewSpec::validate() const {
  grid.validate();
  const auto positive = [](double value, const char* name) {
    if (!(value > 0) || !std::isfinite(value)) {
      throw InvalidArgument(std::string("checkerboard views: ") + name + " must be positive");
    }
  };
  positive(square_m, "square_m");
  positive(min_distance_m, "min_distance_m");
  positive(horizontal_fov_deg, "horizontal_fov_deg");
  if (!(max_distance_m >= min_distance_m)) {
    throw InvalidArgument("checkerboard views: max_distance_m must be >= min_distance_m");
  }
  if (!(max_tilt_deg >= 0 && max_tilt_deg < 90)) {
    throw InvalidArgument("checkerboard views: max_tilt_deg must be in [0, 90)");
  }
  if (width_px <= 0 || height_px <= 0) {
    throw InvalidArgument("checkerboard views: the image size must be positive");
  }
  if (!(noise_sigma_grey >= 0)) {
    throw InvalidArgument("checkerboard views: noise_sigma_grey must not be negative");
  }
}

CheckerboardView random_checkerboard_view(const CheckerboardViewSpec& spec, std::uint64_t seed) {
  spec.validate();
  const Camera camera = view_camera(spec);
  const Checkerboard board(spec.grid, spec.square_m);
  Draw draw(seed);
  Scene scene;
  scene.camera = camera;
  const Placement placement = draw_placement(draw, spec, camera, board);
  scene.targets.push_back({"board", board.print(kPrintPxPerSquare), placement.camera_from_board});
  if (spec.conditions == CheckerboardViewSpec::Conditions::kVaried) {
    draw_background(draw, draw_background_choice(draw, !spec.background_photos.empty()),
                    spec.background_photos, scene.background);
  }
  apply_conditions(draw, spec, scene);
  CheckerboardView view;
  view.rendered = render(scene, draw.bits());
  view.distance_m = placement.distance_m;
  view.tilt_deg = placement.tilt_deg;
  view.min_square_px = min_square_width_px(spec.grid, view.rendered.truth.front().keypoints_px);
  return view;
}

std::vector<CheckerboardView> random_checkerboard_views(const CheckerboardViewSpec& spec, int count,
                                                        std::uint64_t seed) {
  std::vector<CheckerboardView> views;
  views.reserve(static_cast<std::size_t>(std::max(count, 0)));
  for (int i = 0; i < count; ++i) {
    views.push_back(random_checkerboard_view(spec, seed + static_cast<std::uint64_t>(i)));
  }
  return views;
}

cv::Mat random_empty_view(const CheckerboardViewSpec& spec, std::uint64_t seed) {
  spec.validate();
  Draw draw(seed);
  Scene scene;
  scene.camera = view_camera(spec);
  if (spec.conditions == CheckerboardViewSpec::Conditions::kVaried) {
    scene.background.kind = Background::Kind::kTexture;
    scene.background.texture_seed = draw.bits();
    scene.background.grey = draw.uniform(80, 180);
  }
  apply_conditions(draw, spec, scene);
  return render(scene, draw.bits()).gray;
}

double min_square_width_px(const CheckerboardGrid& grid,
                           const std::vector<Eigen::Vector2d>& corners) {
  double best = std::numeric_limits<double>::infinity();
  for (int row = 0; row + 1 < grid.rows; ++row) {
    for (int col = 0; col + 1 < grid.cols; ++col) {
      const Eigen::Vector2d& a = corners[row * grid.cols + col];
      const Eigen::Vector2d& b = corners[row * grid.cols + col + 1];
      const Eigen::Vector2d& c = corners[(row + 1) * grid.cols + col + 1];
      const Eigen::Vector2d& d = corners[(row + 1) * grid.cols + col];
      // Area over the mean length of a pair of opposite sides: the distance between them.
      const double area = 0.5 * std::abs(cross2(c - a, d - b));
      const double width_across_ab_cd = area / (0.5 * ((b - a).norm() + (c - d).norm()));
      const double width_across_bc_da = area / (0.5 * ((c - b).norm() + (a - d).norm()));
      best = std::min({best, width_across_ab_cd, width_across_bc_da});
    }
  }
  return best;
}

}  // namespace waymark
