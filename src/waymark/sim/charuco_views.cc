#include <waymark/sim/charuco_views.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>

#include <waymark/core/camera.h>
#include <waymark/core/error.h>
#include <waymark/core/units.h>
#include <waymark/markers/family.h>
#include <waymark/sim/internal/view_geometry.h>
#include <waymark/sim/internal/view_randomness.h>

namespace waymark {
namespace {

using sim_internal::Draw;

constexpr double kImageEdgeMarginPx = 2.0;
// Poses tried before the view is declared impossible.
constexpr int kPlacementAttempts = 4000;
// Views that are phone photos shrunk without a low-pass filter, as OpenCV's ChArUco tutorial
// photos are (their edges step from paper to ink within one pixel, stair-stepped by 0.2 px RMS
// along their length; bench/README.md, "charuco").
constexpr double kShrunkFraction = 0.5;

void require(bool ok, const std::string& message) {
  if (!ok) throw InvalidArgument("charuco views: " + message);
}

struct Placement {
  Rigid3 camera_from_board;
  std::vector<MarkerTruth> markers;
};

// A pose with the squares in view and every marker's longest side in the side range; the
// markers' corners are the projection of the print's keypoints (the renderer's own truth).
std::optional<Placement> try_place(Draw& draw, const CharucoViewSpec& spec, const Camera& camera,
                                   const CharucoBoardSpec& board, const TargetPrint& print) {
  const double side_px = draw.log_uniform(spec.min_side_px, spec.max_side_px);
  const double tilt_rad = deg_to_rad(draw.uniform(spec.min_tilt_deg, spec.max_tilt_deg));
  const Eigen::Vector2d centre_px(draw.uniform(0, camera.width_px() - 1),
                                  draw.uniform(0, camera.height_px() - 1));
  const Eigen::Vector3d ray = camera.ray(centre_px);
  const double spin_rad = deg_to_rad(draw.uniform(0, 360));
  const double axis_rad = deg_to_rad(draw.uniform(0, 360));
  const double distance_m = camera.fx_px() * board.marker_m / side_px;
  Placement p;
  p.camera_from_board = Rigid3(sim_internal::facing_rotation(ray, spin_rad, tilt_rad, axis_rad),
                               ray * (distance_m / ray.z()));
  const double half_w = 0.5 * board.squares_x * board.square_m;
  const double half_h = 0.5 * board.squares_y * board.square_m;
  for (const Eigen::Vector3d& corner :
       {Eigen::Vector3d(-half_w, -half_h, 0), Eigen::Vector3d(half_w, -half_h, 0),
        Eigen::Vector3d(half_w, half_h, 0), Eigen::Vector3d(-half_w, half_h, 0)}) {
    const std::optional<Eigen::Vector2d> px = camera.project(p.camera_from_board * corner);
    if (!px || px->x() < kImageEdgeMarginPx || px->y() < kImageEdgeMarginPx ||
        px->x() > camera.width_px() - 1 - kImageEdgeMarginPx ||
        px->y() > camera.height_px() - 1 - kImageEdgeMarginPx) {
      return std::nullopt;
    }
  }
  const MarkerFamily& family = marker_family(board.family);
  const double tilt_deg = sim_internal::seen_tilt_deg(p.camera_from_board);
  for (int id = 0; id < board.marker_count(); ++id) {
    MarkerTruth m;
    m.family = &family;
    m.id = id;
    m.tilt_deg = tilt_deg;
    for (int k = 0; k < 4; ++k) {
      m.corners_px[k] =
          *camera.project(p.camera_from_board * print.keypoints_in_target[4 * id + k]);
    }
    for (int k = 0; k < 4; ++k) {
      m.side_px = std::max(m.side_px, (m.corners_px[(k + 1) % 4] - m.corners_px[k]).norm());
    }
    if (m.side_px < spec.min_side_px || m.side_px > spec.max_side_px) return std::nullopt;
    p.markers.push_back(m);
  }
  return p;
}

// A half-plane through `point` on the side of `normal`, as a polygon reaching far beyond the
// image.
std::vector<Eigen::Vector2d> half_plane(const Eigen::Vector2d& point, const Eigen::Vector2d& normal,
                                        double reach_px) {
  const Eigen::Vector2d along(-normal.y(), normal.x());
  return {point - reach_px * along, point + reach_px * along, point + reach_px * (along + normal),
          point + reach_px * (normal - along)};
}

void apply_phone_conditions(Draw& draw, const CharucoViewSpec& spec, const Placement& placement,
                            Scene& scene) {
  Lighting& light = scene.lighting;
  light.gain = draw.uniform(0.75, 1.1);
  light.offset_grey = draw.uniform(-10, 15);
  light.gradient = Eigen::Vector2d(draw.uniform(-0.3, 0.3), draw.uniform(-0.3, 0.3));
  light.contrast = draw.uniform(0.6, 0.95);
  scene.blur.gaussian_sigma_px = draw.uniform(0.6, 1.4);  // soft focus, unless shrunk
  scene.noise_sigma_grey = draw.uniform(1, 3);
  sim_internal::draw_phone_processing(draw, {kShrunkFraction, 0.9, 0.3, 1.2, 70, 95}, scene);
  if (draw.chance(0.3)) {
    // Through a random marker, so the edge crosses the board.
    const MarkerTruth& m = placement.markers[static_cast<std::size_t>(
        draw.below(static_cast<int>(placement.markers.size())))];
    const double angle = draw.uniform(0, 2 * std::numbers::pi);
    Shadow shadow;
    shadow.polygon_px =
        half_plane(0.5 * (m.corners_px[0] + m.corners_px[2]), {std::cos(angle), std::sin(angle)},
                   4.0 * (spec.width_px + spec.height_px));
    shadow.factor = draw.uniform(0.55, 0.85);
    scene.shadows.push_back(std::move(shadow));
  }
}

}  // namespace

void CharucoViewSpec::validate() const {
  require(width_px > 0 && height_px > 0, "the image size must be positive");
  require(std::isfinite(horizontal_fov_deg) && horizontal_fov_deg > 0 && horizontal_fov_deg < 170,
          "horizontal_fov_deg must be in (0, 170)");
  require(std::isfinite(min_marker_fraction) && min_marker_fraction > 0 &&
              max_marker_fraction >= min_marker_fraction && max_marker_fraction < 1,
          "the marker fraction range must have 0 < min_marker_fraction <= max_marker_fraction < 1");
  require(std::isfinite(margin_squares) && margin_squares >= 0, "margin_squares must be >= 0");
  require(std::isfinite(min_side_px) && min_side_px >= 4 && std::isfinite(max_side_px) &&
              max_side_px >= min_side_px,
          "the side range must have 4 <= min_side_px <= max_side_px");
  require(min_tilt_deg >= 0 && max_tilt_deg >= min_tilt_deg && max_tilt_deg <= 80,
          "the tilt range must have 0 <= min_tilt_deg <= max_tilt_deg <= 80");
  require(background != MarkerViewSpec::BackgroundKind::kPhoto || !background_photos.empty(),
          "background kPhoto needs background_photos");
  for (const cv::Mat& photo : background_photos) {
    require(!photo.empty() && photo.type() == CV_8UC1,
            "background_photos must be non-empty 8-bit grayscale images");
  }
  CharucoBoardSpec check = board;
  check.marker_m = board.square_m * max_marker_fraction;
  check.validate();
}

CharucoView random_charuco_view(const CharucoViewSpec& spec, std::uint64_t seed) {
  spec.validate();
  const Camera camera =
      Camera::from_horizontal_fov_deg(spec.horizontal_fov_deg, spec.width_px, spec.height_px);
  Draw draw(seed);
  CharucoView view;
  view.marker_fraction = draw.uniform(spec.min_marker_fraction, spec.max_marker_fraction);
  CharucoBoardSpec board = spec.board;
  board.marker_m = board.square_m * view.marker_fraction;
  const TargetPrint print = print_charuco_board(board, kCharucoPrintPxPerCell, spec.margin_squares);
  std::optional<Placement> placement;
  for (int attempt = 0; attempt < kPlacementAttempts && !placement; ++attempt) {
    placement = try_place(draw, spec, camera, board, print);
  }
  require(placement.has_value(), "no pose fits the board in a " + std::to_string(spec.width_px) +
                                     "x" + std::to_string(spec.height_px) +
                                     " image with markers of " + std::to_string(spec.min_side_px) +
                                     ".." + std::to_string(spec.max_side_px) +
                                     " px; widen the side range or use a larger image");

  Scene scene;
  scene.camera = camera;
  scene.targets.push_back({"charuco", print, placement->camera_from_board});
  sim_internal::draw_view_background(draw, spec.background, spec.background_photos,
                                     scene.background);
  if (spec.conditions == CharucoViewSpec::Conditions::kPhone) {
    apply_phone_conditions(draw, spec, *placement, scene);
  }
  view.rendered = render(scene, draw.bits());
  view.markers = std::move(placement->markers);
  return view;
}

}  // namespace waymark
