#include <waymark/sim/marker_object_views.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <set>
#include <string>

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

#include <waymark/core/camera.h>
#include <waymark/core/error.h>
#include <waymark/core/units.h>
#include <waymark/markers/family.h>
#include <waymark/markers/marker_geometry.h>
#include <waymark/markers/marker_print.h>
#include <waymark/sim/internal/view_geometry.h>
#include <waymark/sim/internal/view_randomness.h>

namespace waymark {
namespace {

using sim_internal::Draw;

constexpr double kImageEdgeMarginPx = 2.0;
constexpr double kBoxGapPx = 4.0;  // free image space between two boxes' outlines
constexpr int kPlacementAttempts = 3000;
constexpr int kLightAttempts = 200;
// Print pixels along a box's longest edge. A face's print is plain paper, so it needs only
// enough pixels that the box's edges fall on them (the box is sized to its print's pixels).
constexpr int kBoxPrintPx = 32;
// Print pixels per cell of a tag: nearest-neighbour texturing keeps the cells exact at any
// whole number.
constexpr int kTagPrintPxPerCell = 2;
// A tag is its own target this far in front of its face (metres): the face beneath it is its
// paper out to the face's edges, and the tag's size (its margin) need not fall on the face's
// print pixels. Pixels where both are seen are sampled on the renderer's grid, so the tag's
// edges there are exact to its edge grid (1/32 px at the default edge_supersample).
constexpr double kTagLiftM = 1e-6;
// Nested shadow polygons whose product is the core's shadow: a stepped penumbra that the blur
// of the conditions smooths.
constexpr int kShadowLayers = 6;

void require(bool ok, const std::string& message) {
  if (!ok) throw InvalidArgument("marker object views: " + message);
}

// One face of a box, in the box frame (origin at its centre): the face frame's axes (x, y in the
// face, the outward normal) and centre, and the face's extent along x and y in print pixels.
struct Face {
  Eigen::Vector3d x, y, normal, centre;
  int cols = 0, rows = 0;
  double tilt_deg = 0;
  bool tagged = false;
  double shade = 1;  // paper grey / 255
  // Tagged faces: the printed square's side and the paper from it to the nearest face edge.
  double tag_side_m = 0;
  double margin_cells = 0;
  const MarkerFamily* family = nullptr;
  std::array<Eigen::Vector2d, 4> corners_px;  // the tag's printed square as seen
  double side_px = 0;
};

struct Box {
  Rigid3 camera_from_box;
  Eigen::Vector3d half_m;  // half the box's extent along its x, y, z
  double metres_per_print_px = 0;
  bool standing = true;
  std::vector<Face> faces;                     // the faces the camera sees
  std::array<Eigen::Vector2d, 8> vertices_px;  // vertex i at (+-x, +-y, +-z) by bits 0, 1, 2
  Eigen::AlignedBox2d outline_px;
};

Eigen::Vector3d vertex_in_box(const Box& box, int i) {
  return {(i & 1 ? 1 : -1) * box.half_m.x(), (i & 2 ? 1 : -1) * box.half_m.y(),
          (i & 4 ? 1 : -1) * box.half_m.z()};
}

// A rotation drawn uniformly (Shoemake's subgroup algorithm).
Eigen::Quaterniond uniform_rotation(Draw& draw) {
  const double u1 = draw.uniform(0, 1);
  const double a = 2 * std::numbers::pi * draw.uniform(0, 1);
  const double b = 2 * std::numbers::pi * draw.uniform(0, 1);
  return Eigen::Quaterniond(std::sqrt(u1) * std::cos(b), std::sqrt(1 - u1) * std::sin(a),
                            std::sqrt(1 - u1) * std::cos(a), std::sqrt(u1) * std::sin(b));
}

// The six faces of a box of half extents `half_m` in the box frame, their frames turned by a
// quarter turn each, with print extents from `print_px` (the box's extent in print pixels).
std::array<Face, 6> box_faces(Draw& draw, const Eigen::Vector3d& half_m,
                              const Eigen::Vector3i& print_px) {
  std::array<Face, 6> faces;
  for (int f = 0; f < 6; ++f) {
    Face& face = faces[f];
    const int axis = f / 2;
    face.normal = Eigen::Vector3d::Zero();
    face.normal[axis] = f % 2 == 0 ? 1 : -1;
    face.centre = face.normal * half_m[axis];
    // Side faces are printed upright (y along the box's z); top and bottom along its y.
    const Eigen::Vector3d up = axis == 2 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ();
    face.y = up;
    face.x = up.cross(face.normal);
    for (int turn = draw.below(4); turn > 0; --turn) {
      const Eigen::Vector3d x = face.y;
      face.y = -face.x;
      face.x = x;
    }
    const auto extent = [&](const Eigen::Vector3d& direction) {
      int out = 0;
      for (int i = 0; i < 3; ++i) out += std::abs(direction[i]) > 0.5 ? print_px[i] : 0;
      return out;
    };
    face.cols = extent(face.x);
    face.rows = extent(face.y);
  }
  return faces;
}

Rigid3 box_from_face(const Face& face) {
  Eigen::Matrix3d rotation;
  rotation << face.x, face.y, face.normal;
  return Rigid3(Eigen::Quaterniond(rotation), face.centre);
}

double longest_side(const std::array<Eigen::Vector2d, 4>& corners) {
  double side = 0;
  for (int k = 0; k < 4; ++k) side = std::max(side, (corners[(k + 1) % 4] - corners[k]).norm());
  return side;
}

// The camera of the view, looking `elevation` below the horizon and rolled by `roll`: the
// rotation from a world frame with z up.
Eigen::Matrix3d camera_from_world(double elevation_rad, double roll_rad) {
  Eigen::Matrix3d base;
  base.row(0) = Eigen::Vector3d(1, 0, 0);
  base.row(1) = Eigen::Vector3d(0, -std::sin(elevation_rad), -std::cos(elevation_rad));
  base.row(2) = Eigen::Vector3d(0, std::cos(elevation_rad), -std::sin(elevation_rad));
  return Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix() * base;
}

// Light per face from one direction (Lambert, plus ambient) such that every two faces seen
// differ by 20..70 % in brightness; false when no light of kLightAttempts does.
bool light_faces(Draw& draw, const Eigen::Matrix3d& camera_from_world_rotation, Box& box) {
  const Eigen::Matrix3d box_from_world =
      box.camera_from_box.rotation_matrix().transpose() * camera_from_world_rotation;
  for (int attempt = 0; attempt < kLightAttempts; ++attempt) {
    const double elevation = deg_to_rad(draw.uniform(25, 75));
    const double azimuth = draw.uniform(0, 2 * std::numbers::pi);
    const Eigen::Vector3d light_in_box =
        box_from_world * Eigen::Vector3d(std::cos(elevation) * std::cos(azimuth),
                                         std::cos(elevation) * std::sin(azimuth),
                                         std::sin(elevation));
    const double ambient = draw.uniform(0.15, 0.35);
    bool ok = true;
    for (Face& face : box.faces) {
      face.shade = ambient + (1 - ambient) * std::max(0.0, face.normal.dot(light_in_box));
    }
    for (std::size_t i = 0; i < box.faces.size() && ok; ++i) {
      for (std::size_t j = i + 1; j < box.faces.size() && ok; ++j) {
        const double a = box.faces[i].shade;
        const double b = box.faces[j].shade;
        const double difference = std::abs(a - b) / std::max(a, b);
        ok = difference >= 0.2 && difference <= 0.7;
      }
    }
    if (ok) return true;
  }
  return false;
}

// Sizes the tag of a face seen within the tilt limit: centred, with the drawn margin of paper
// to the face's shorter sides.
bool size_tag(Draw& draw, const MarkerObjectViewSpec& spec, const Camera& camera, const Box& box,
              Face& face) {
  const int grid = face.family->grid_cells();
  face.margin_cells = draw.uniform(spec.min_margin_cells, spec.max_margin_cells);
  face.tag_side_m = std::min(face.cols, face.rows) * box.metres_per_print_px * grid /
                    (grid + 2 * face.margin_cells);
  const Rigid3 camera_from_face = box.camera_from_box * box_from_face(face);
  const std::array<Eigen::Vector3d, 4> corners = marker_corners_in_marker(face.tag_side_m);
  for (int k = 0; k < 4; ++k) {
    face.corners_px[k] = *camera.project(camera_from_face * corners[k]);
  }
  face.side_px = longest_side(face.corners_px);
  return face.side_px >= spec.min_side_px && face.side_px <= spec.max_side_px;
}

std::optional<Box> try_place_box(Draw& draw, const MarkerObjectViewSpec& spec, const Camera& camera,
                                 const Eigen::Matrix3d& world_rotation,
                                 const std::vector<Box>& placed, int tags_before) {
  Box box;
  Eigen::Vector3d extent_m = Eigen::Vector3d::Constant(spec.box_side_m);
  if (!draw.chance(spec.cube_fraction)) {
    extent_m.y() *= draw.uniform(0.6, 1);
    extent_m.z() *= draw.uniform(0.6, 1);
    std::swap(extent_m[0], extent_m[draw.below(3)]);
    std::swap(extent_m[1], extent_m[1 + draw.below(2)]);
  }
  box.standing = !draw.chance(spec.floating_fraction);
  // A tag is about 0.8 of its face: the distance that gives the drawn side.
  const double side_px = draw.log_uniform(spec.min_side_px, spec.max_side_px);
  const double distance_m = camera.fx_px() * 0.8 * extent_m.maxCoeff() / side_px;
  const Eigen::Vector2d centre_px(draw.uniform(0, camera.width_px() - 1),
                                  draw.uniform(0, camera.height_px() - 1));
  const Eigen::Vector3d ray = camera.ray(centre_px);
  const Eigen::Quaterniond rotation =
      box.standing ? Eigen::Quaterniond(world_rotation *
                                        Eigen::AngleAxisd(draw.uniform(0, 2 * std::numbers::pi),
                                                          Eigen::Vector3d::UnitZ())
                                            .toRotationMatrix())
                   : uniform_rotation(draw);
  box.camera_from_box = Rigid3(rotation, ray * (distance_m / ray.z()));
  box.metres_per_print_px = extent_m.maxCoeff() / kBoxPrintPx;
  Eigen::Vector3i print_px;
  for (int i = 0; i < 3; ++i) {
    print_px[i] = std::max(1, static_cast<int>(std::lround(extent_m[i] / box.metres_per_print_px)));
    box.half_m[i] = 0.5 * print_px[i] * box.metres_per_print_px;
  }

  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d p = box.camera_from_box * vertex_in_box(box, i);
    if (!(p.z() > 1e-3)) return std::nullopt;
    box.vertices_px[i] = *camera.project(p);
    box.outline_px.extend(box.vertices_px[i]);
  }
  if ((box.outline_px.min().array() < kImageEdgeMarginPx).any() ||
      box.outline_px.max().x() > camera.width_px() - 1 - kImageEdgeMarginPx ||
      box.outline_px.max().y() > camera.height_px() - 1 - kImageEdgeMarginPx) {
    return std::nullopt;
  }
  for (const Box& other : placed) {
    Eigen::AlignedBox2d grown = other.outline_px;
    grown.extend(grown.min() - Eigen::Vector2d::Constant(kBoxGapPx));
    grown.extend(grown.max() + Eigen::Vector2d::Constant(kBoxGapPx));
    if (grown.intersects(box.outline_px)) return std::nullopt;
  }

  int tags = 0;
  for (Face& face : box_faces(draw, box.half_m, print_px)) {
    const Rigid3 camera_from_face = box.camera_from_box * box_from_face(face);
    face.tilt_deg = sim_internal::seen_tilt_deg(camera_from_face);
    if (face.tilt_deg >= 90) continue;  // a back face: never drawn
    // A box on the ground is never seen from below.
    if (box.standing && face.normal.z() < -0.5) return std::nullopt;
    face.tagged = face.tilt_deg <= spec.max_tag_tilt_deg;
    if (face.tagged) {
      face.family = &marker_family(
          spec.families[static_cast<std::size_t>(tags_before + tags) % spec.families.size()]);
      if (!size_tag(draw, spec, camera, box, face)) return std::nullopt;
      ++tags;
    }
    box.faces.push_back(face);
  }
  if (tags < 2) return std::nullopt;
  if (!light_faces(draw, world_rotation, box)) return std::nullopt;
  return box;
}

// The soft shadow of `box` beyond one outline edge of a tagged face (a bottom edge of a
// standing box when one is on the outline, else any; of those the dimmest face's, the one
// turned from the light), reaching 0.3..1 of that tag's side outward: nested polygons in the
// outer half-plane of that edge of the box's convex outline, so it never darkens the box
// itself. Nothing when the shadow would reach another box.
void add_shadow(Draw& draw, const Box& box, const std::vector<Box>& boxes, Scene& scene) {
  std::vector<cv::Point2f> points;
  for (const Eigen::Vector2d& v : box.vertices_px) points.emplace_back(v.x(), v.y());
  std::vector<int> hull;
  cv::convexHull(points, hull);
  const auto on_outline = [&](int a, int b) {
    for (std::size_t i = 0; i < hull.size(); ++i) {
      const int p = hull[i];
      const int q = hull[(i + 1) % hull.size()];
      if ((p == a && q == b) || (p == b && q == a)) return true;
    }
    return false;
  };
  struct Candidate {
    int a, b;
    double rank;
    double side_px;
  };
  std::vector<Candidate> candidates;
  for (const Face& face : box.faces) {
    if (!face.tagged) continue;
    // The face's corner vertices in order round it.
    std::array<int, 4> corner;
    for (int k = 0; k < 4; ++k) {
      const double sx = (k == 1 || k == 2) ? 1 : -1;
      const double sy = k >= 2 ? 1 : -1;
      const Eigen::Vector3d p = face.centre + sx * face.x.cwiseProduct(box.half_m).norm() * face.x +
                                sy * face.y.cwiseProduct(box.half_m).norm() * face.y;
      corner[k] = (p.x() > 0 ? 1 : 0) | (p.y() > 0 ? 2 : 0) | (p.z() > 0 ? 4 : 0);
    }
    for (int k = 0; k < 4; ++k) {
      const int a = corner[k];
      const int b = corner[(k + 1) % 4];
      if (!on_outline(a, b)) continue;
      const bool bottom = box.standing && (a & 4) == 0 && (b & 4) == 0;
      candidates.push_back({a, b, face.shade - (bottom ? 10 : 0), face.side_px});
    }
  }
  if (candidates.empty()) return;
  const Candidate& edge =
      *std::min_element(candidates.begin(), candidates.end(),
                        [](const Candidate& l, const Candidate& r) { return l.rank < r.rank; });
  const Eigen::Vector2d a = box.vertices_px[edge.a];
  const Eigen::Vector2d b = box.vertices_px[edge.b];
  const Eigen::Vector2d along = (b - a).normalized();
  Eigen::Vector2d outward(-along.y(), along.x());
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& v : box.vertices_px) centroid += v / 8;
  if (outward.dot(a - centroid) < 0) outward = -outward;
  const double reach_px = draw.uniform(0.3, 1.0) * edge.side_px;
  const double kept = draw.uniform(0.35, 0.7);
  std::vector<Shadow> layers;
  Eigen::AlignedBox2d extent;
  for (int k = 0; k < kShadowLayers; ++k) {
    const double t = static_cast<double>(k) / (kShadowLayers - 1);
    const double spread = 0.25 * reach_px * t;
    const double length = reach_px * (0.6 + 0.4 * t);
    Shadow layer;
    layer.polygon_px = {a - spread * along, b + spread * along,
                        b + spread * along + length * outward,
                        a - spread * along + length * outward};
    layer.factor = std::pow(kept, 1.0 / kShadowLayers);
    for (const Eigen::Vector2d& p : layer.polygon_px) extent.extend(p);
    layers.push_back(std::move(layer));
  }
  for (const Box& other : boxes) {
    if (&other != &box && other.outline_px.intersects(extent)) return;
  }
  for (Shadow& layer : layers) scene.shadows.push_back(std::move(layer));
}

// The face's print: plain paper of the face's grey.
TargetPrint face_print(const Box& box, const Face& face) {
  TargetPrint print;
  const double s = box.metres_per_print_px;
  print.gray = cv::Mat(face.rows, face.cols, CV_8UC1, cv::Scalar(std::round(255 * face.shade)));
  print.metres_per_pixel = s;
  print.top_left_in_target_m = Eigen::Vector2d(-0.5 * face.cols * s, 0.5 * face.rows * s);
  return print;
}

// The face's tag: ink black, its white cells the face's paper.
TargetPrint tag_print(const Face& face, int id) {
  TargetPrint print = print_marker(*face.family, id, face.tag_side_m, kTagPrintPxPerCell, 0);
  print.gray.convertTo(print.gray, CV_8UC1, face.shade);
  return print;
}

}  // namespace

void MarkerObjectViewSpec::validate() const {
  require(width_px > 0 && height_px > 0, "the image size must be positive");
  require(std::isfinite(horizontal_fov_deg) && horizontal_fov_deg > 0 && horizontal_fov_deg < 170,
          "horizontal_fov_deg must be in (0, 170)");
  require(!families.empty(), "families must name at least one family");
  require(boxes_per_image >= 1, "boxes_per_image must be at least 1");
  require(std::isfinite(box_side_m) && box_side_m > 0, "box_side_m must be positive");
  require(cube_fraction >= 0 && cube_fraction <= 1, "cube_fraction must be in [0, 1]");
  require(floating_fraction >= 0 && floating_fraction <= 1, "floating_fraction must be in [0, 1]");
  require(shadow_chance >= 0 && shadow_chance <= 1, "shadow_chance must be in [0, 1]");
  require(std::isfinite(min_side_px) && min_side_px >= 8 && std::isfinite(max_side_px) &&
              max_side_px >= min_side_px,
          "the side range must have 8 <= min_side_px <= max_side_px");
  require(std::isfinite(min_margin_cells) && min_margin_cells >= 0.1 &&
              std::isfinite(max_margin_cells) && max_margin_cells >= min_margin_cells,
          "the margin range must have 0.1 <= min_margin_cells <= max_margin_cells");
  require(max_tag_tilt_deg > 0 && max_tag_tilt_deg <= 85, "max_tag_tilt_deg must be in (0, 85]");
  require(background != MarkerViewSpec::BackgroundKind::kPhoto || !background_photos.empty(),
          "background kPhoto needs background_photos");
  for (const cv::Mat& photo : background_photos) {
    require(!photo.empty() && photo.type() == CV_8UC1,
            "background_photos must be non-empty 8-bit grayscale images");
  }
  std::set<std::string> seen;
  for (const std::string& name : families) {
    require(seen.insert(name).second, "family " + name + " is listed twice");
    // Three tags per box at most, shared out among the families.
    require(marker_family(name).code_count() >= 3 * boxes_per_image,
            "too few ids in " + name + " for " + std::to_string(boxes_per_image) + " boxes");
  }
}

MarkerObjectView random_marker_object_view(const MarkerObjectViewSpec& spec, std::uint64_t seed) {
  spec.validate();
  const Camera camera =
      Camera::from_horizontal_fov_deg(spec.horizontal_fov_deg, spec.width_px, spec.height_px);
  Draw draw(seed);
  const Eigen::Matrix3d world_rotation =
      camera_from_world(deg_to_rad(draw.uniform(10, 60)), deg_to_rad(draw.uniform(-10, 10)));
  std::vector<Box> boxes;
  int tag_count = 0;
  for (int b = 0; b < spec.boxes_per_image; ++b) {
    std::optional<Box> box;
    for (int attempt = 0; attempt < kPlacementAttempts && !box; ++attempt) {
      box = try_place_box(draw, spec, camera, world_rotation, boxes, tag_count);
    }
    require(box.has_value(), "cannot place box " + std::to_string(b + 1) + " of " +
                                 std::to_string(spec.boxes_per_image) +
                                 " without overlap; ask for fewer boxes, smaller tags or a "
                                 "larger image");
    for (const Face& face : box->faces) tag_count += face.tagged ? 1 : 0;
    boxes.push_back(std::move(*box));
  }

  // Ids per family, tag i of the view being of families[i % size].
  std::vector<std::vector<int>> ids(spec.families.size());
  for (std::size_t f = 0; f < spec.families.size(); ++f) {
    const int count = tag_count / static_cast<int>(spec.families.size()) +
                      (static_cast<int>(f) < tag_count % static_cast<int>(spec.families.size()));
    ids[f] = sim_internal::draw_distinct_ids(draw, {}, marker_family(spec.families[f]).code_count(),
                                             count);
  }

  Scene scene;
  scene.camera = camera;
  MarkerObjectView view;
  int tag = 0;
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    for (std::size_t f = 0; f < boxes[b].faces.size(); ++f) {
      const Face& face = boxes[b].faces[f];
      const std::string name = "box" + std::to_string(b) + "_face" + std::to_string(f);
      const Rigid3 camera_from_face = boxes[b].camera_from_box * box_from_face(face);
      scene.targets.push_back({name, face_print(boxes[b], face), camera_from_face});
      if (face.tagged) {
        const std::size_t family = static_cast<std::size_t>(tag) % spec.families.size();
        const int id = ids[family][static_cast<std::size_t>(tag) / spec.families.size()];
        ObjectTag truth;
        truth.marker.family = face.family;
        truth.marker.id = id;
        truth.marker.tilt_deg = face.tilt_deg;
        truth.marker.corners_px = face.corners_px;  // the renderer's truth replaces them below
        truth.box = static_cast<int>(b);
        truth.target = static_cast<int>(scene.targets.size());
        truth.margin_cells = face.margin_cells;
        truth.paper_grey = std::round(255 * face.shade);
        view.tags.push_back(truth);
        ++tag;
        scene.targets.push_back(
            {name + "_tag", tag_print(face, id),
             camera_from_face * Rigid3(Eigen::Quaterniond::Identity(), {0, 0, kTagLiftM})});
      }
    }
  }
  sim_internal::draw_view_background(draw, spec.background, spec.background_photos,
                                     scene.background);
  for (const Box& box : boxes) {
    if (draw.chance(spec.shadow_chance)) add_shadow(draw, box, boxes, scene);
  }
  if (spec.conditions == MarkerObjectViewSpec::Conditions::kVaried) {
    sim_internal::draw_varied_conditions(draw, spec.width_px, spec.height_px, scene);
    sim_internal::draw_phone_processing(draw, {0.3, 0.5, 0.3, 1.2, 70, 95}, scene);
  }

  view.rendered = render(scene, draw.bits());
  for (ObjectTag& t : view.tags) {
    const std::vector<Eigen::Vector2d>& keypoints =
        view.rendered.truth[static_cast<std::size_t>(t.target)].keypoints_px;
    std::copy(keypoints.begin(), keypoints.end(), t.marker.corners_px.begin());
    t.marker.side_px = longest_side(t.marker.corners_px);
  }
  return view;
}

}  // namespace waymark
