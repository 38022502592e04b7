#include <waymark/sim/marker_views.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <random>
#include <set>
#include <span>
#include <string>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <waymark/core/camera.h>
#include <waymark/core/error.h>
#include <waymark/core/homography.h>
#include <waymark/core/plane_geometry.h>
#include <waymark/core/rigid3.h>
#include <waymark/core/units.h>
#include <waymark/markers/marker_geometry.h>
#include <waymark/markers/marker_print.h>
#include <waymark/sim/internal/view_geometry.h>
#include <waymark/sim/internal/view_randomness.h>

namespace waymark {
namespace {

using Quad = std::array<Eigen::Vector2d, 4>;
using sim_internal::Draw;
using sim_internal::draw_varied_conditions;

// Free paper kept around each quiet zone, in cells: no other marker, shadow or image edge there.
constexpr double kMarginCells = 1.0;
constexpr double kImageEdgeMarginPx = 2.0;
// Poses tried per marker before the view is declared impossible.
constexpr int kPlacementAttempts = 4000;
// Occluders of classic borders reach this far into the quiet zone (cells), as a finger or a
// cable would; for reversed borders the ring lies between data cells, so they stay on it.
constexpr double kOccluderPadCells = 0.5;
constexpr double kMaxOccludedFraction = 0.3;

double polygon_area(std::span<const Eigen::Vector2d> polygon) {
  return std::abs(signed_polygon_area(polygon));
}

double quad_area(const Quad& q) { return polygon_area(q); }

// The homography of the printed square: (s, t) in units of its side from its top-left corner,
// s along the top edge, t down the left edge, to image pixels.
class SquareMap {
 public:
  // The four corners are those of a projected square, never degenerate.
  explicit SquareMap(const Quad& corners_px)
      : h_(*Homography::from_points({Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0),
                                     Eigen::Vector2d(1, 1), Eigen::Vector2d(0, 1)},
                                    corners_px)) {}
  Eigen::Vector2d operator()(double s, double t) const { return h_.map(Eigen::Vector2d(s, t)); }

 private:
  Homography h_;
};

// The black ring in cells of the printed grid: its outer edge is the square [offset,
// offset + side]^2 (x right, y down from the printed square's top-left), its inner edge one cell
// inside.
struct Ring {
  double offset = 0;
  double side = 0;
};

Ring black_ring(const MarkerFamily& family) {
  if (family.border_polarity() == BorderPolarity::kBlackInside) {
    return {static_cast<double>(family.border_offset_cells()),
            static_cast<double>(family.border_side_cells())};
  }
  return {family.border_offset_cells() - 1.0, family.border_side_cells() + 2.0};
}

Quad cell_square(const SquareMap& map, double grid, double lo, double hi) {
  return {map(lo / grid, lo / grid), map(hi / grid, lo / grid), map(hi / grid, hi / grid),
          map(lo / grid, hi / grid)};
}

struct Placed {
  const MarkerFamily* family = nullptr;
  Rigid3 camera_from_marker;
  Quad corners_px;
  double side_px = 0;
  double tilt_deg = 0;
  Eigen::AlignedBox2d reserved_px;  // quiet zone plus margin, axis-aligned in the image
};

std::optional<Eigen::AlignedBox2d> reserved_box(const Camera& camera, const MarkerFamily& family,
                                                double side_m, const Rigid3& camera_from_marker) {
  const double half =
      side_m * (0.5 + (kDefaultQuietZoneCells + kMarginCells) / family.grid_cells());
  Eigen::AlignedBox2d box;
  for (const Eigen::Vector2d& c : {Eigen::Vector2d(-half, half), Eigen::Vector2d(half, half),
                                   Eigen::Vector2d(half, -half), Eigen::Vector2d(-half, -half)}) {
    const std::optional<Eigen::Vector2d> px =
        camera.project(camera_from_marker * Eigen::Vector3d(c.x(), c.y(), 0));
    if (!px) return std::nullopt;
    box.extend(*px);
  }
  const Eigen::Vector2d lo(kImageEdgeMarginPx, kImageEdgeMarginPx);
  const Eigen::Vector2d hi(camera.width_px() - 1 - kImageEdgeMarginPx,
                           camera.height_px() - 1 - kImageEdgeMarginPx);
  if ((box.min().array() < lo.array()).any() || (box.max().array() > hi.array()).any()) {
    return std::nullopt;
  }
  return box;
}

std::optional<Placed> try_place(Draw& draw, const MarkerViewSpec& spec, const Camera& camera,
                                const MarkerFamily& family, const std::vector<Placed>& placed) {
  const double side_px = draw.log_uniform(spec.min_side_px, spec.max_side_px);
  const double tilt_rad = deg_to_rad(draw.uniform(spec.min_tilt_deg, spec.max_tilt_deg));
  const Eigen::Vector2d centre_px(draw.uniform(0, camera.width_px() - 1),
                                  draw.uniform(0, camera.height_px() - 1));
  const Eigen::Vector3d ray = camera.ray(centre_px);
  const Eigen::Quaterniond rotation = sim_internal::facing_rotation(
      ray, deg_to_rad(draw.uniform(0, 360)), tilt_rad, deg_to_rad(draw.uniform(0, 360)));
  const double distance_m = camera.fx_px() * spec.marker_side_m / side_px;
  Placed p;
  p.family = &family;
  p.camera_from_marker = Rigid3(rotation, ray * (distance_m / ray.z()));
  const std::optional<Eigen::AlignedBox2d> box =
      reserved_box(camera, family, spec.marker_side_m, p.camera_from_marker);
  if (!box) return std::nullopt;
  for (const Placed& other : placed) {
    if (box->intersects(other.reserved_px)) return std::nullopt;
  }
  p.reserved_px = *box;
  const std::array<Eigen::Vector3d, 4> corners = marker_corners_in_marker(spec.marker_side_m);
  for (int i = 0; i < 4; ++i) {
    p.corners_px[i] = *camera.project(p.camera_from_marker * corners[i]);
  }
  for (int i = 0; i < 4; ++i) {
    p.side_px = std::max(p.side_px, (p.corners_px[(i + 1) % 4] - p.corners_px[i]).norm());
  }
  // Perspective makes the seen side depart a little from the drawn one; keep the bucket honest.
  if (p.side_px < spec.min_side_px || p.side_px > spec.max_side_px) return std::nullopt;
  p.tilt_deg = sim_internal::seen_tilt_deg(p.camera_from_marker);
  return p;
}

std::vector<Placed> place_markers(Draw& draw, const MarkerViewSpec& spec, const Camera& camera) {
  std::vector<Placed> placed;
  for (int i = 0; i < spec.markers_per_image; ++i) {
    const MarkerFamily& family =
        marker_family(spec.families[static_cast<std::size_t>(i) % spec.families.size()]);
    std::optional<Placed> p;
    for (int attempt = 0; attempt < kPlacementAttempts && !p; ++attempt) {
      p = try_place(draw, spec, camera, family, placed);
    }
    if (!p) {
      throw InvalidArgument("marker views: cannot place " + std::to_string(spec.markers_per_image) +
                            " markers of " + std::to_string(spec.min_side_px) + ".." +
                            std::to_string(spec.max_side_px) + " px without overlap in " +
                            std::to_string(spec.width_px) + "x" + std::to_string(spec.height_px) +
                            "; ask for fewer or smaller markers or a larger image");
    }
    placed.push_back(*p);
  }
  return placed;
}

// The ids a family's markers are drawn from: its family_ids entry, else `ids` (empty: any).
const std::vector<int>& id_pool(const MarkerViewSpec& spec, const std::string& family) {
  const auto it = spec.family_ids.find(family);
  return it != spec.family_ids.end() ? it->second : spec.ids;
}

// Conditions and the stressors that act on the whole image (light, blur, noise). The hot spot of
// uneven light goes near a marker when there is one, where it hurts.
void apply_image_stressors(Draw& draw, const MarkerViewSpec& spec,
                           const std::vector<Placed>& placed, Scene& scene) {
  if (spec.conditions == MarkerViewSpec::Conditions::kVaried) {
    draw_varied_conditions(draw, spec.width_px, spec.height_px, scene);
  }
  const MarkerStressors& s = spec.stressors;
  if (s.uneven_light) {
    Lighting& light = scene.lighting;
    light.gradient = Eigen::Vector2d(draw.uniform(-0.8, 0.8), draw.uniform(-0.8, 0.8));
    light.gain = draw.uniform(0.5, 1.3);
    light.contrast = draw.uniform(0.3, 0.6);
    light.offset_grey = 0;
    light.specular_peak_grey = 0;
    if (draw.chance(0.5)) {
      Eigen::Vector2d centre(draw.uniform(0, spec.width_px - 1),
                             draw.uniform(0, spec.height_px - 1));
      double radius_px = 0.1 * spec.width_px;
      if (!placed.empty()) {
        const Placed& p =
            placed[static_cast<std::size_t>(draw.below(static_cast<int>(placed.size())))];
        centre = 0.25 * (p.corners_px[0] + p.corners_px[1] + p.corners_px[2] + p.corners_px[3]) +
                 p.side_px * Eigen::Vector2d(draw.uniform(-0.5, 0.5), draw.uniform(-0.5, 0.5));
        radius_px = p.side_px * draw.uniform(0.5, 1.5);
      }
      light.specular_centre_px = centre;
      light.specular_radius_px = radius_px;
      light.specular_peak_grey = draw.uniform(40, 120);
    }
  }
  if (s.gaussian_blur_sigma_px > 0) scene.blur.gaussian_sigma_px = s.gaussian_blur_sigma_px;
  if (s.motion_blur_px > 0) {
    scene.blur.motion_length_px = s.motion_blur_px;
    scene.blur.motion_angle_deg = draw.uniform(0, 180);
  }
  if (s.noise_sigma_grey > 0) scene.noise_sigma_grey = s.noise_sigma_grey;
}

// The part of `box` on the side of the line through `point` where normal . (x - point) >= 0
// (Sutherland-Hodgman against one half-plane).
std::vector<Eigen::Vector2d> clip_box(const Eigen::AlignedBox2d& box, const Eigen::Vector2d& point,
                                      const Eigen::Vector2d& normal) {
  const std::vector<Eigen::Vector2d> corners = {
      box.min(), {box.max().x(), box.min().y()}, box.max(), {box.min().x(), box.max().y()}};
  std::vector<Eigen::Vector2d> out;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const Eigen::Vector2d& a = corners[i];
    const Eigen::Vector2d& b = corners[(i + 1) % corners.size()];
    const double da = normal.dot(a - point);
    const double db = normal.dot(b - point);
    if (da >= 0) out.push_back(a);
    if ((da >= 0) != (db >= 0)) out.push_back(a + (b - a) * (da / (da - db)));
  }
  return out;
}

void add_shadow(Draw& draw, const Placed& p, Scene& scene) {
  const Eigen::Vector2d centre =
      0.25 * (p.corners_px[0] + p.corners_px[1] + p.corners_px[2] + p.corners_px[3]);
  const Eigen::Vector2d point =
      centre + 0.25 * p.side_px * Eigen::Vector2d(draw.uniform(-1, 1), draw.uniform(-1, 1));
  const double angle = draw.uniform(0, 2 * std::numbers::pi);
  Shadow shadow;
  shadow.polygon_px = clip_box(p.reserved_px, point, {std::cos(angle), std::sin(angle)});
  shadow.factor = draw.uniform(0.4, 0.7);
  if (shadow.polygon_px.size() >= 3) scene.shadows.push_back(std::move(shadow));
}

// A quarter turn of a point of the printed grid about its centre.
Eigen::Vector2d turn_cell(const Eigen::Vector2d& cell, double grid, int quarter_turns) {
  Eigen::Vector2d p = cell;
  for (int i = 0; i < quarter_turns; ++i) p = Eigen::Vector2d(grid - p.y(), p.x());
  return p;
}

// The covered part of the ring (pieces, as cell quads) and the occluder polygon (cells) over the
// top side (a strip of length `extent` starting `start` of the free length in) or the top-left
// corner (arms of length `extent`), before turning.
struct OcclusionCells {
  std::vector<std::array<Eigen::Vector2d, 4>> pieces;
  std::vector<Eigen::Vector2d> polygon;
};

OcclusionCells occlusion_cells(const Ring& ring, bool corner, double start, double extent,
                               double pad) {
  const double a = ring.offset;
  const auto rect = [](double x0, double y0, double x1, double y1) {
    return std::array<Eigen::Vector2d, 4>{Eigen::Vector2d(x0, y0), Eigen::Vector2d(x1, y0),
                                          Eigen::Vector2d(x1, y1), Eigen::Vector2d(x0, y1)};
  };
  OcclusionCells out;
  if (corner) {
    out.pieces = {rect(a, a, a + extent, a + 1), rect(a, a + 1, a + 1, a + extent)};
    out.polygon = {{a - pad, a - pad}, {a + extent, a - pad}, {a + extent, a + 1},
                   {a + 1, a + 1},     {a + 1, a + extent},   {a - pad, a + extent}};
  } else {
    const double x0 = a + 1 + start * (ring.side - 2 - extent);
    out.pieces = {rect(x0, a, x0 + extent, a + 1)};
    out.polygon = {{x0, a - pad}, {x0 + extent, a - pad}, {x0 + extent, a + 1}, {x0, a + 1}};
  }
  return out;
}

// Adds an occluder covering `fraction` of the marker's black ring in image area, found by
// bisection on the occluder's extent (perspective makes the ring's cells unequal in the image).
// Records the covered fraction and the polygon in `truth`.
void add_occluder(Draw& draw, const Placed& p, double fraction, Scene& scene, MarkerTruth& truth) {
  const MarkerFamily& family = *p.family;
  const double grid = family.grid_cells();
  const Ring ring = black_ring(family);
  const SquareMap map(p.corners_px);
  const double ring_area =
      quad_area(cell_square(map, grid, ring.offset, ring.offset + ring.side)) -
      quad_area(cell_square(map, grid, ring.offset + 1, ring.offset + ring.side - 1));
  const int turns = draw.below(4);
  const double start = draw.uniform(0, 1);
  const auto covered = [&](bool corner, double extent) {
    double area = 0;
    for (const auto& piece : occlusion_cells(ring, corner, start, extent, 0).pieces) {
      std::vector<Eigen::Vector2d> image;
      for (const Eigen::Vector2d& c : piece) {
        const Eigen::Vector2d t = turn_cell(c, grid, turns);
        image.push_back(map(t.x() / grid, t.y() / grid));
      }
      area += polygon_area(image);
    }
    return area / ring_area;
  };
  // A side strip stays between the corners; a corner's arms start one cell long.
  const auto range = [&](bool corner) {
    return corner ? std::pair{1.0, ring.side - 1} : std::pair{0.0, ring.side - 2};
  };
  bool corner = draw.chance(0.5);
  if (fraction < covered(corner, range(corner).first) ||
      fraction > covered(corner, range(corner).second)) {
    corner = !corner;
  }
  auto [lo, hi] = range(corner);
  if (fraction < covered(corner, lo) || fraction > covered(corner, hi)) {
    throw InvalidArgument("marker views: cannot cover " + std::to_string(fraction) +
                          " of the border of a " + std::string(family.name()) +
                          " marker; ask for a fraction in 0.05..0.3");
  }
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (covered(corner, mid) < fraction ? lo : hi) = mid;
  }
  const double extent = 0.5 * (lo + hi);
  const double pad =
      family.border_polarity() == BorderPolarity::kBlackInside ? kOccluderPadCells : 0.0;
  Occluder occluder;
  occluder.grey = draw.chance(0.5) ? draw.uniform(10, 50) : draw.uniform(200, 250);
  for (const Eigen::Vector2d& c : occlusion_cells(ring, corner, start, extent, pad).polygon) {
    const Eigen::Vector2d t = turn_cell(c, grid, turns);
    occluder.polygon_px.push_back(map(t.x() / grid, t.y() / grid));
  }
  truth.occluded_border_fraction = covered(corner, extent);
  truth.occluder_px = occluder.polygon_px;
  scene.occluders.push_back(std::move(occluder));
}

Camera view_camera(const MarkerViewSpec& spec) {
  return Camera::from_horizontal_fov_deg(spec.horizontal_fov_deg, spec.width_px, spec.height_px);
}

void require(bool ok, const std::string& message) {
  if (!ok) throw InvalidArgument("marker views: " + message);
}

}  // namespace

void MarkerStressors::validate() const {
  require(std::isfinite(gaussian_blur_sigma_px) && gaussian_blur_sigma_px >= 0 &&
              gaussian_blur_sigma_px <= 50,
          "stressors.gaussian_blur_sigma_px must be in 0..50 px");
  require(std::isfinite(motion_blur_px) && motion_blur_px >= 0 && motion_blur_px <= 200,
          "stressors.motion_blur_px must be in 0..200 px");
  require(std::isfinite(noise_sigma_grey) && noise_sigma_grey >= 0,
          "stressors.noise_sigma_grey must not be negative");
  require(occluded_border_fraction == 0 || (occluded_border_fraction >= 0.02 &&
                                            occluded_border_fraction <= kMaxOccludedFraction),
          "stressors.occluded_border_fraction must be 0 (none) or in 0.02..0.3");
}

void MarkerViewSpec::validate() const {
  require(width_px > 0 && height_px > 0, "the image size must be positive");
  require(std::isfinite(horizontal_fov_deg) && horizontal_fov_deg > 0 && horizontal_fov_deg < 170,
          "horizontal_fov_deg must be in (0, 170)");
  require(!families.empty(), "families must name at least one family");
  require(std::isfinite(marker_side_m) && marker_side_m > 0, "marker_side_m must be positive");
  require(markers_per_image >= 0, "markers_per_image must not be negative");
  require(std::isfinite(min_side_px) && min_side_px >= 4 && max_side_px >= min_side_px &&
              std::isfinite(max_side_px),
          "the side range must have 4 <= min_side_px <= max_side_px");
  require(min_tilt_deg >= 0 && max_tilt_deg >= min_tilt_deg && max_tilt_deg <= 85,
          "the tilt range must have 0 <= min_tilt_deg <= max_tilt_deg <= 85");
  require(background != BackgroundKind::kPhoto || !background_photos.empty(),
          "background kPhoto needs background_photos");
  for (const cv::Mat& photo : background_photos) {
    require(!photo.empty() && photo.type() == CV_8UC1,
            "background_photos must be non-empty 8-bit grayscale images");
  }
  std::set<std::string> seen;
  for (std::size_t f = 0; f < families.size(); ++f) {
    require(seen.insert(families[f]).second, "family " + families[f] + " is listed twice");
    const MarkerFamily& family = marker_family(families[f]);  // throws for an unknown name
    const int count = markers_per_image / static_cast<int>(families.size()) +
                      (static_cast<int>(f) < markers_per_image % static_cast<int>(families.size()));
    const std::vector<int>& pool = id_pool(*this, families[f]);
    for (int id : pool) {
      require(family.has_id(id), "id " + std::to_string(id) + " is not an id of " + families[f]);
    }
    const int available = pool.empty() ? family.code_count() : static_cast<int>(pool.size());
    require(available >= count, "too few ids for " + std::to_string(count) + " markers of " +
                                    families[f] + " per view (ids never repeat in a view)");
    const std::set<int> unique_ids(pool.begin(), pool.end());
    require(unique_ids.size() == pool.size(), "the ids of " + families[f] + " must not repeat");
  }
  for (const auto& [family, family_pool] : family_ids) {
    require(seen.count(family) > 0,
            "family_ids names " + family + ", which is not one of the families drawn");
  }
  stressors.validate();
}

MarkerView random_marker_view(const MarkerViewSpec& spec, std::uint64_t seed) {
  spec.validate();
  const Camera camera = view_camera(spec);
  Draw draw(seed);
  const std::vector<Placed> placed = place_markers(draw, spec, camera);

  Scene scene;
  scene.camera = camera;
  std::vector<MarkerTruth> markers(placed.size());
  for (std::size_t f = 0; f < spec.families.size(); ++f) {
    const MarkerFamily& family = marker_family(spec.families[f]);
    std::vector<std::size_t> mine;
    for (std::size_t i = f; i < placed.size(); i += spec.families.size()) mine.push_back(i);
    const std::vector<int> ids =
        sim_internal::draw_distinct_ids(draw, id_pool(spec, std::string(family.name())),
                                        family.code_count(), static_cast<int>(mine.size()));
    for (std::size_t k = 0; k < mine.size(); ++k) {
      markers[mine[k]].family = &family;
      markers[mine[k]].id = ids[k];
    }
  }
  for (std::size_t i = 0; i < placed.size(); ++i) {
    scene.targets.push_back({"marker_" + std::to_string(i),
                             print_marker(*markers[i].family, markers[i].id, spec.marker_side_m, 1),
                             placed[i].camera_from_marker});
  }
  sim_internal::draw_view_background(draw, spec.background, spec.background_photos,
                                     scene.background);
  apply_image_stressors(draw, spec, placed, scene);
  for (std::size_t i = 0; i < placed.size(); ++i) {
    if (spec.stressors.shadow_edge) add_shadow(draw, placed[i], scene);
    if (spec.stressors.occluded_border_fraction > 0) {
      add_occluder(draw, placed[i], spec.stressors.occluded_border_fraction, scene, markers[i]);
    }
  }

  MarkerView view;
  view.rendered = render(scene, draw.bits());
  for (std::size_t i = 0; i < placed.size(); ++i) {
    const std::vector<Eigen::Vector2d>& keypoints = view.rendered.truth[i].keypoints_px;
    std::copy(keypoints.begin(), keypoints.end(), markers[i].corners_px.begin());
    markers[i].side_px = placed[i].side_px;
    markers[i].tilt_deg = placed[i].tilt_deg;
  }
  view.markers = std::move(markers);
  return view;
}

cv::Mat random_empty_marker_view(const MarkerViewSpec& spec, std::uint64_t seed) {
  spec.validate();
  Draw draw(seed);
  Scene scene;
  scene.camera = view_camera(spec);
  sim_internal::draw_view_background(draw, spec.background, spec.background_photos,
                                     scene.background);
  apply_image_stressors(draw, spec, {}, scene);
  return render(scene, draw.bits()).gray;
}

std::array<std::array<Eigen::Vector2d, 4>, 2> marker_border_ring_px(
    const MarkerFamily& family, const std::array<Eigen::Vector2d, 4>& corners_px) {
  const SquareMap map(corners_px);
  const Ring ring = black_ring(family);
  const double grid = family.grid_cells();
  return {cell_square(map, grid, ring.offset, ring.offset + ring.side),
          cell_square(map, grid, ring.offset + 1, ring.offset + ring.side - 1)};
}

}  // namespace waymark
