#pragma once
// Seeded random views of tags printed on the faces of boxes and cubes, with exact ground truth:
// the generator that tests and the marker benchmark share for what phone photos of tagged foam
// cubes show (issue 12). Unlike marker_views, a tag's paper ends a fraction of a cell beyond its
// printed square, at the face's edge, and right beyond that edge lies another face of the box,
// at 90 degrees to the first in 3-D and lit differently, or the box's shadow, or the background.
//
// A view holds boxes_per_image boxes, each standing upright on the ground (seen from above by a
// camera looking 10..60 degrees down) or, with floating_fraction, floating at any orientation;
// a cube or, with 1 - cube_fraction, a box whose shorter edges are 0.6..1 of its longest. Every
// face the camera sees within max_tag_tilt_deg of face-on carries a tag (faces seen more
// obliquely are blank paper), and every box shows at least two tags. Each tag is printed
// upright in one of four quarter turns, centred on its face, with a margin of paper from its
// printed square to the nearest face edge drawn per face from [min_margin_cells,
// max_margin_cells] (a face longer one way has more paper that way); the tag is a target of its
// own a micrometre in front of its face, so where both are seen the renderer samples them (its
// edges exact to 1/32 px at the default edge_supersample). The paper of a face has the
// grey of a Lambertian face under one light per box (ambient 0.15..0.35; adjacent faces differ
// by 20..70 % in brightness), so a dim face's paper and the white cells of its tag are the same
// grey below 255. Boxes do not overlap in the image; each face is an opaque target and back
// faces are not drawn, so no face hides another's tag or its quiet zone (a box is convex). With
// shadow_chance, a box casts a soft-edged shadow (35..70 % of the light kept, a sharp contact
// edge, a soft far edge) from one outline edge of a tagged face outward onto what lies beyond.
// The camera is an ideal pinhole.

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include <waymark/sim/marker_views.h>
#include <waymark/sim/renderer.h>

namespace waymark {

struct MarkerObjectViewSpec {
  // Image size (px) and the ideal pinhole's horizontal field of view (degrees, < 170).
  int width_px = 640;
  int height_px = 480;
  double horizontal_fov_deg = 70.0;
  // Families drawn (family.h names); tag i of a view is of families[i % size]. Ids are random
  // and never repeat within a family in one view.
  std::vector<std::string> families{"apriltag_36h11"};
  int boxes_per_image = 2;  // >= 1; they must fit without overlap
  // The longest edge of a box, metres. Only poses depend on it.
  double box_side_m = 0.08;
  double cube_fraction = 0.5;      // in [0, 1]
  double floating_fraction = 0.3;  // in [0, 1]
  // The longest side of every tag's printed square as seen, px.
  double min_side_px = 20;
  double max_side_px = 120;
  // Paper from the printed square to the nearest face edge, cells; at least 0.1.
  double min_margin_cells = 0.25;
  double max_margin_cells = 1.0;
  // Faces seen more obliquely carry no tag, degrees in (0, 85].
  double max_tag_tilt_deg = 75;
  double shadow_chance = 0.5;  // per box, in [0, 1]
  enum class Conditions {
    kClean,  // ideal light, no blur, noise, sharpening or compression
    // MarkerViewSpec::Conditions::kVaried's light, blur and noise, then a phone's processing:
    // on 30 % of views a shrink by nearest neighbour from 5 times the size (sharp,
    // stair-stepped edges, Scene::downscale_factor), sharpening (amount 0.3..1.2, radius
    // 0.8..1.6 px) on half the views and JPEG at 70..95.
    kVaried,
  };
  Conditions conditions = Conditions::kVaried;
  MarkerViewSpec::BackgroundKind background = MarkerViewSpec::BackgroundKind::kMixed;
  std::vector<cv::Mat> background_photos;  // CV_8UC1 photos, any size; needed by kPhoto

  // Throws InvalidArgument naming the first bad field.
  void validate() const;
};

struct ObjectTag {
  // Family, id, the printed square's corners TL, TR, BR, BL as printed (the face target's
  // keypoints), its longest side as seen and the face's tilt.
  MarkerTruth marker;
  int box = 0;              // which box of the view
  int target = 0;           // the tag's index in rendered.truth (target "box<b>_face<f>_tag")
  double margin_cells = 0;  // paper from the printed square to the nearest face edge, cells
  double paper_grey = 0;    // the face's paper in its print, 0..255
};

struct MarkerObjectView {
  // One target per face drawn (tagged or blank), each tagged one followed by its tag's.
  RenderedImage rendered;
  std::vector<ObjectTag> tags;
};

// The view drawn from `seed`; views from nearby seeds are independent. Throws InvalidArgument
// for a bad spec, or when the boxes cannot be placed (ask for fewer or smaller tags or a larger
// image).
MarkerObjectView random_marker_object_view(const MarkerObjectViewSpec& spec, std::uint64_t seed);

}  // namespace waymark
