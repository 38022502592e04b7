#pragma once
// Seeded random views of square fiducial markers with exact ground truth: the one synthetic-scene
// generator that the marker detector's tests and the marker benchmark share (as
// checkerboard_views.h is for checkerboards). A view holds markers_per_image markers, each its
// own plane at its own pose: a printed square of side_px pixels as seen (drawn log-uniformly in
// [min_side_px, max_side_px]), tilted by [min_tilt_deg, max_tilt_deg] about a random axis in its
// plane, turned by any angle in its plane, anywhere in the image with its quiet zone and a
// margin in view. No two markers overlap, and no marker reaches into another's quiet zone or
// margin. Each is print_marker's image (markers/marker_print.h) with its default quiet zone of
// one white cell. The camera is an ideal pinhole with the given field of view.
//
// Stressors come on top of the conditions, each one what users meet: uneven light, a shadow
// edge across each marker, blur, noise and occlusion of part of each marker's black border.

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include <waymark/markers/family.h>
#include <waymark/sim/renderer.h>
#include <waymark/sim/scene.h>

namespace waymark {

struct MarkerStressors {
  // A strong light gradient (up to 80 % across the image in x and in y), gain 0.5..1.3, low
  // contrast (0.3..0.6: ink and paper 89..166 at 0.3) and, on half the views, a specular hot spot
  // (40..120 grey levels, radius about a marker side) centred near one marker. Default off.
  bool uneven_light = false;
  // A straight shadow edge through each marker, near its centre at a random angle, keeping
  // 40..70 % of the light on one side (Scene::shadows). The shadow ends at the marker's margin,
  // so it darkens no other marker. Default off.
  bool shadow_edge = false;
  // Gaussian blur sigma (px) and linear motion blur length (px, random direction). Replace the
  // blur that Conditions::kVaried draws when set. Default 0 = off.
  double gaussian_blur_sigma_px = 0;
  double motion_blur_px = 0;
  // Sensor noise (grey levels); replaces the noise that kVaried draws when set. Default 0.
  double noise_sigma_grey = 0;
  // Fraction of each marker's black border ring covered (in image area), 0 (none, default) or
  // 0.02..0.3: an occluder (Scene::occluders, dark 10..50 or light 200..250 grey at random) over
  // part of one side or over one corner (at random; a corner when a side strip cannot cover
  // that much) that covers border only, reaching outward half a cell into the quiet zone (ArUco,
  // classic AprilTag) but never onto data cells. The fraction is exact in image area: the
  // occluder's extent is solved for under the marker's perspective.
  double occluded_border_fraction = 0;

  void validate() const;
};

struct MarkerViewSpec {
  // Image size (px) and the ideal pinhole camera's horizontal field of view (degrees, < 170).
  // Defaults 640x480, 70.
  int width_px = 640;
  int height_px = 480;
  double horizontal_fov_deg = 70.0;
  // Families drawn (family.h names); marker i of a view is of families[i % size], so a view with
  // two families and several markers shows both. Default apriltag_36h11.
  std::vector<std::string> families{"apriltag_36h11"};
  // Ids drawn from (every family must have them); empty (default) = any id of the family. Ids
  // never repeat within a family in one view, so there must be enough of them.
  std::vector<int> ids;
  // Ids drawn from for particular families (a family name of `families` -> its ids), in place of
  // `ids` for that family, under the same rules: for views that mix families whose ids differ,
  // such as a family's codes that lie closest to another family's. Default empty.
  std::map<std::string, std::vector<int>> family_ids;
  // Markers per view, >= 0; they must fit without overlap (random_marker_view throws if not).
  // Default 1.
  int markers_per_image = 1;
  // Physical side of the printed square, metres: with side_px it sets each marker's distance
  // (camera.fx * marker_side_m / side_px). Only poses depend on it. Default 0.1.
  double marker_side_m = 0.1;
  // Side of the printed square as seen, px: the longest of its four sides in the image (a side
  // along the tilt axis keeps its length, so this is the marker's scale). Default 30..60 px.
  double min_side_px = 30;
  double max_side_px = 60;
  // Angle between the marker's normal and the line of sight, degrees, in [0, 85]. Default 0..30.
  double min_tilt_deg = 0;
  double max_tilt_deg = 30;
  enum class Conditions {
    // Ideal light, no blur, noise or compression: only the stressors.
    kClean,
    // What cameras meet, as CheckerboardViewSpec::Conditions::kVaried: random gain, offset,
    // gradient, sometimes low contrast or a hot spot, blur, noise up to 6 grey levels, JPEG.
    kVaried,
  };
  Conditions conditions = Conditions::kClean;
  enum class BackgroundKind {
    kTexture,  // procedural clutter with edges and corners (default)
    kPhoto,    // one of background_photos at random
    kUniform,  // uniform grey 60..200
    kMixed,    // texture 50 %, photo 30 % (texture when there are none), uniform 20 %
  };
  BackgroundKind background = BackgroundKind::kTexture;
  // CV_8UC1 photos, any size, needed by kPhoto. One of exactly width_px x height_px is used pixel
  // for pixel (any other is resized to the image, aspect ratio not kept), so a caller that wants a
  // photo at a given scale (cover-scaled, or at its native pixel scale) prepares it at that size.
  std::vector<cv::Mat> background_photos;
  MarkerStressors stressors;

  // Throws InvalidArgument naming the first bad field (unknown family, id out of range, too few
  // ids, family_ids for a family not drawn, ranges out of order or out of bounds, kPhoto without
  // photos).
  void validate() const;
};

struct MarkerTruth {
  const MarkerFamily* family = nullptr;
  int id = 0;
  // The printed square's corners TL, TR, BR, BL as printed (marker_print.h keypoints), px.
  std::array<Eigen::Vector2d, 4> corners_px;
  double side_px = 0;  // the longest side of the printed square in the image
  double tilt_deg = 0;
  // Fraction of the black border ring's image area under the occluder (0 when none).
  double occluded_border_fraction = 0;
  // The occluder's polygon in the image (px; Scene::occluders), empty when none.
  std::vector<Eigen::Vector2d> occluder_px;
};

struct MarkerView {
  // rendered.truth[i] is markers[i] (target "marker_<i>"), with the full keypoint visibility.
  RenderedImage rendered;
  std::vector<MarkerTruth> markers;
};

// The view drawn from `seed`; views from nearby seeds are independent. Throws InvalidArgument
// for a bad spec, or when the markers cannot be placed without overlap (ask for fewer or smaller
// markers or a larger image).
MarkerView random_marker_view(const MarkerViewSpec& spec, std::uint64_t seed);

// A frame without markers: the spec's background, conditions and image-wide stressors (light,
// blur, noise), for false-positive counts.
cv::Mat random_empty_marker_view(const MarkerViewSpec& spec, std::uint64_t seed);

// The black border ring of a marker seen with printed-square corners `corners_px` (TL, TR, BR,
// BL): its outer and inner edge as image quadrilaterals in the same corner order, through the
// homography of the printed square (exact for a pinhole). ArUco and classic AprilTag: the
// printed square and the square one cell inside it; reversed borders: the square one cell
// outside the border square (family.h) and the border square itself.
std::array<std::array<Eigen::Vector2d, 4>, 2> marker_border_ring_px(
    const MarkerFamily& family, const std::array<Eigen::Vector2d, 4>& corners_px);

}  // namespace waymark
