#include <waymark/sim/scene.h>

#include <cmath>
#include <numbers>
#include <set>
#include <string>

#include <waymark/core/error.h>

namespace waymark {
namespace {

bool finite(const Eigen::Vector2d& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }

void require(bool ok, const std::string& message) {
  if (!ok) throw InvalidArgument(message);
}

}  // namespace

void Lighting::validate() const {
  require(std::isfinite(gain) && gain >= 0, "lighting gain must be finite and >= 0");
  require(std::isfinite(offset_grey), "lighting offset_grey must be finite");
  require(finite(gradient), "lighting gradient must be finite");
  require(std::isfinite(contrast) && contrast >= 0, "lighting contrast must be finite and >= 0");
  require(finite(specular_centre_px), "lighting specular_centre_px must be finite");
  require(std::isfinite(specular_radius_px) && specular_radius_px > 0,
          "lighting specular_radius_px must be > 0");
  require(std::isfinite(specular_peak_grey) && specular_peak_grey >= 0,
          "lighting specular_peak_grey must be >= 0");
}

void Blur::validate() const {
  require(std::isfinite(gaussian_sigma_px) && gaussian_sigma_px >= 0,
          "blur gaussian_sigma_px must be >= 0");
  require(gaussian_sigma_px <= 50, "blur gaussian_sigma_px must be <= 50 px");
  require(std::isfinite(motion_length_px) && motion_length_px >= 0,
          "blur motion_length_px must be >= 0");
  require(motion_length_px <= 200, "blur motion_length_px must be <= 200 px");
  require(std::isfinite(motion_angle_deg), "blur motion_angle_deg must be finite");
}

void Sharpening::validate() const {
  require(std::isfinite(amount) && amount >= 0 && amount <= 10,
          "sharpening amount must be in 0..10 (0 = off)");
  require(std::isfinite(radius_px) && radius_px > 0 && radius_px <= 20,
          "sharpening radius_px must be in (0, 20] px");
}

Occluder Occluder::circle(const Eigen::Vector2d& centre_px, double radius_px, double grey) {
  require(radius_px > 0 && std::isfinite(radius_px), "occluder circle radius must be > 0");
  // Enough vertices that the polygon departs from the circle by < 0.01 px: the sagitta of a
  // chord is r (1 - cos(pi / n)) ~ r pi^2 / (2 n^2).
  const int n = std::max(
      16, static_cast<int>(std::ceil(std::numbers::pi * std::sqrt(radius_px / (2 * 0.01)))));
  Occluder occluder;
  occluder.grey = grey;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * std::numbers::pi * i / n;
    occluder.polygon_px.push_back(centre_px +
                                  radius_px * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return occluder;
}

Occluder Occluder::rectangle(const Eigen::Vector2d& min_px, const Eigen::Vector2d& max_px,
                             double grey) {
  Occluder occluder;
  occluder.grey = grey;
  occluder.polygon_px = {min_px, {max_px.x(), min_px.y()}, max_px, {min_px.x(), max_px.y()}};
  return occluder;
}

bool Occluder::contains(const Eigen::Vector2d& p) const {
  bool inside = false;
  const std::size_t n = polygon_px.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d& a = polygon_px[i];
    const Eigen::Vector2d& b = polygon_px[j];
    // On the edge counts as inside: the occluder's anti-aliased rim already hides the point.
    const Eigen::Vector2d ab = b - a;
    const Eigen::Vector2d ap = p - a;
    const double cross = ab.x() * ap.y() - ab.y() * ap.x();
    if (std::abs(cross) <= 1e-12 * std::max(1.0, ab.squaredNorm()) && ap.dot(ab) >= 0 &&
        ap.dot(ab) <= ab.squaredNorm()) {
      return true;
    }
    if ((a.y() > p.y()) != (b.y() > p.y()) &&
        p.x() < a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y())) {
      inside = !inside;
    }
  }
  return inside;
}

void Occluder::validate() const {
  require(polygon_px.size() >= 3, "an occluder polygon needs at least 3 vertices");
  for (const auto& v : polygon_px) require(finite(v), "occluder vertices must be finite");
  require(std::isfinite(grey) && grey >= 0 && grey <= 255, "occluder grey must be in 0..255");
}

void Shadow::validate() const {
  require(polygon_px.size() >= 3, "a shadow polygon needs at least 3 vertices");
  for (const auto& v : polygon_px) require(finite(v), "shadow vertices must be finite");
  require(std::isfinite(factor) && factor >= 0 && factor < 1,
          "shadow factor must be in [0, 1) (the light left inside the shadow)");
}

void Background::validate() const {
  require(std::isfinite(grey) && grey >= 0 && grey <= 255, "background grey must be in 0..255");
  if (kind == Kind::kImage) {
    require(!image.empty() && image.type() == CV_8UC1,
            "background image must be a non-empty 8-bit grayscale image");
  }
}

void Scene::validate() const {
  // Camera validates itself on construction; a default-constructed one has no size.
  require(camera.width_px() > 0 && camera.height_px() > 0,
          "scene camera has no image size; construct it with the intrinsics");
  std::set<std::string> names;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const SceneTarget& t = targets[i];
    const std::string which = "scene target " + std::to_string(i) + " ('" + t.name + "')";
    require(!t.name.empty(), "scene target " + std::to_string(i) + " needs a name");
    require(names.insert(t.name).second, which + ": the name is used twice; names must be unique");
    require(!t.print.gray.empty() && t.print.gray.type() == CV_8UC1,
            which + ": print must be a non-empty 8-bit grayscale image");
    require(t.print.metres_per_pixel > 0 && std::isfinite(t.print.metres_per_pixel),
            which + ": print metres_per_pixel must be > 0");
    require(t.camera_from_target.translation_m().allFinite() &&
                t.camera_from_target.rotation().coeffs().allFinite(),
            which + ": pose must be finite");
  }
  background.validate();
  lighting.validate();
  blur.validate();
  require(std::isfinite(noise_sigma_grey) && noise_sigma_grey >= 0,
          "scene noise_sigma_grey must be >= 0");
  sharpening.validate();
  for (std::size_t i = 0; i < shadows.size(); ++i) {
    try {
      shadows[i].validate();
    } catch (const InvalidArgument& e) {
      throw InvalidArgument("shadow " + std::to_string(i) + ": " + e.what());
    }
  }
  for (std::size_t i = 0; i < occluders.size(); ++i) {
    try {
      occluders[i].validate();
    } catch (const InvalidArgument& e) {
      throw InvalidArgument("occluder " + std::to_string(i) + ": " + e.what());
    }
  }
  require(jpeg_quality >= 0 && jpeg_quality <= 100,
          "scene jpeg_quality must be 0 (off) or 1..100, got " + std::to_string(jpeg_quality));
  require(downscale_factor >= 1 && downscale_factor <= 9 && downscale_factor % 2 == 1,
          "scene downscale_factor must be 1 (off), 3, 5, 7 or 9, got " +
              std::to_string(downscale_factor));
  require(supersample >= 1 && supersample <= 16,
          "scene supersample must be 1..16, got " + std::to_string(supersample));
  require(edge_supersample >= supersample && edge_supersample <= 64,
          "scene edge_supersample must be between supersample and 64, got " +
              std::to_string(edge_supersample));
}

}  // namespace waymark
