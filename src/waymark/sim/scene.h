#pragma once
// What the synthetic renderer draws: planar targets seen by a camera, over a background, under
// a lighting model, with blur, sensor noise, sharpening, occluders and JPEG compression. Every
// field is in the conventions of docs/ARCHITECTURE.md (pixel (0,0) is the centre of the top-left
// pixel; grey levels 0 = black .. 255 = white; metres and the camera frame of OpenCV). A Scene is
// a plain value: build one in code, or load one from a YAML scene file (sim/scene_file.h).
//
// The image is formed in this order, which is also the order of the fields' effects:
//   1. targets over the background (box-filtered pixels, exact geometry) -> 0..255
//   2. lighting: contrast about mid grey, then gain x gradient, offset, specular hot spot
//   3. shadows: the lit image multiplied by each shadow's factor inside its polygon
//   4. occluders painted with their own grey (they are not lit)
//   5. Gaussian blur, then linear motion blur
//   (steps 1-5 at downscale_factor times the camera's resolution, then resized down to it
//   by nearest neighbour; off by default)
//   6. Gaussian sensor noise
//   7. sharpening (an unsharp mask, as a phone's image pipeline applies after the sensor),
//      then rounding and saturation to 0..255
//   8. JPEG compression (optional)

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include <waymark/core/camera.h>
#include <waymark/core/rigid3.h>
#include <waymark/core/target_print.h>

namespace waymark {

// One planar target. Its printed face is the target frame's z = 0 plane, seen from +z; a camera
// behind the plane (on its -z side) sees nothing of it: back faces are not drawn and their
// keypoints are reported not visible.
struct SceneTarget {
  std::string name;  // identifies the target in the ground truth; unique within a scene
  TargetPrint print;
  Rigid3 camera_from_target;
};

// The light falling on the scene, applied to every pixel (targets and background alike) as
//   out = gain * (1 + gradient.x * (u / (W-1) - 0.5) + gradient.y * (v / (H-1) - 0.5))
//             * (127.5 + contrast * (reflectance - 127.5)) + offset + specular(u, v)
// and then saturated to 0..255.
struct Lighting {
  // Exposure multiplier; < 1 darkens, > 1 brightens and saturates the paper. Default 1.
  double gain = 1.0;
  // Added grey levels (black level / ambient light); may be negative. Default 0.
  double offset_grey = 0.0;
  // Fraction of the gain by which the light rises from the left to the right image edge (x)
  // and from the top to the bottom edge (y): 0.4 means the right edge is lit 40% more than the
  // left. Uneven light is what breaks global thresholds. Default none.
  Eigen::Vector2d gradient = Eigen::Vector2d::Zero();
  // Scales ink against paper about mid grey (127.5): 0.3 turns black/white into 89/166, as a
  // faded print or haze does. 1 leaves the print as it is. Default 1, must be >= 0.
  double contrast = 1.0;
  // A specular hot spot (a glossy board under an overhead light): an additive Gaussian blob of
  // `specular_peak_grey` at its centre and standard deviation `specular_radius_px`, saturating
  // where it meets the paper. Off when the peak is 0 (the default).
  Eigen::Vector2d specular_centre_px = Eigen::Vector2d::Zero();
  double specular_radius_px = 50.0;  // > 0
  double specular_peak_grey = 0.0;   // >= 0

  void validate() const;
};

// Blur of the optics and of motion, applied after lighting and occluders. Both kernels are
// centred and symmetric, so blur moves no edge or keypoint on average.
struct Blur {
  // Standard deviation of a Gaussian (defocus, lens softness), px. 0 = off (default).
  double gaussian_sigma_px = 0.0;
  // Length of a linear motion streak, px, centred on each point. 0 = off (default).
  double motion_length_px = 0.0;
  // Direction of the streak, degrees from the image x axis toward +y (clockwise on screen).
  double motion_angle_deg = 0.0;

  void validate() const;
};

// The sharpening a phone's image pipeline applies to every photo after demosaicing and noise
// reduction and before JPEG: an unsharp mask
//   out = in + amount * (in - gaussian(in, radius_px)),
// which leaves a light halo beside the light side of every edge and a dark one beside its dark
// side (amount * step * (1 - w0) / 2 at the pixels next to a step on a pixel boundary, w0 the
// kernel's centre weight: 0.3 * amount * step for radius 1 px), steepens blurred edges and
// amplifies the sensor noise with them. The kernel is symmetric, so no edge moves. Off when
// amount is 0 (the default).
struct Sharpening {
  double amount = 0.0;     // >= 0, <= 10; phones use about 0.3..1.5
  double radius_px = 1.0;  // standard deviation of the Gaussian, px, in (0, 20]

  void validate() const;
};

// A shape drawn over the rendered image in a flat grey (a hand, a cable, a sticker). Keypoints
// inside it are reported not visible. The edge is anti-aliased.
struct Occluder {
  std::vector<Eigen::Vector2d> polygon_px;  // >= 3 vertices, pixel coordinates, any winding
  double grey = 0.0;                        // 0..255

  static Occluder circle(const Eigen::Vector2d& centre_px, double radius_px, double grey);
  // The axis-aligned rectangle with corners `min_px` and `max_px` (pixel coordinates).
  static Occluder rectangle(const Eigen::Vector2d& min_px, const Eigen::Vector2d& max_px,
                            double grey);
  // Whether the point lies inside the polygon (even-odd rule); a point on the edge is inside.
  bool contains(const Eigen::Vector2d& point_px) const;
  void validate() const;
};

// A shadow cast across the scene (a person, a shelf edge between the lamp and the marker): inside
// the polygon the lit image (targets and background, after Lighting) is multiplied by `factor`,
// so a shadow edge across a marker is a step in the light that no global or coarse local
// threshold follows. The edge is anti-aliased and sharp (no penumbra); blur softens it with the
// rest of the image. Occluders are painted after shadows and are not darkened.
struct Shadow {
  // >= 3 vertices, pixel coordinates, any winding (a half-plane: a polygon reaching beyond the
  // image).
  std::vector<Eigen::Vector2d> polygon_px;
  // Light left inside the shadow, in [0, 1): 0.4 keeps 40 %. Default 0.5.
  double factor = 0.5;

  void validate() const;
};

// What the camera sees where no target is.
struct Background {
  enum class Kind {
    kUniform,  // `grey` everywhere
    kTexture,  // seeded clutter of shapes with edges and corners, as natural scenes have, so a
               // detector meets false candidates; the same texture_seed gives the same image
    kImage,    // `image` (CV_8UC1, any size), resized to the camera's image size
  };
  Kind kind = Kind::kUniform;
  double grey = 128.0;             // kUniform: 0..255; kTexture: the mean grey of the clutter
  std::uint64_t texture_seed = 1;  // kTexture; separate from the render seed, so a sequence
                                   // of frames keeps its background while the noise changes
  cv::Mat image;                   // kImage

  void validate() const;
};

struct Scene {
  Camera camera;
  std::vector<SceneTarget> targets;
  Background background;
  Lighting lighting;
  Blur blur;
  // Standard deviation of additive Gaussian sensor noise, grey levels. Default 0 (none).
  double noise_sigma_grey = 0.0;
  Sharpening sharpening;
  std::vector<Shadow> shadows;
  std::vector<Occluder> occluders;
  // JPEG quality 1..100 applied to the final image; 0 = no compression (default).
  int jpeg_quality = 0;
  // A photo shrunk by a phone or an editor without a low-pass filter (a nearest-neighbour
  // resize): steps 1-5 are rendered at downscale_factor times the camera's resolution (blur,
  // shadows, occluders and the hot spot scaled with it; a texture background is drawn at the
  // camera's size and enlarged), and each output pixel is the fine pixel at its centre, the
  // mean over a square of 1 / downscale_factor px. Edges come out as single steps between ink
  // and paper with no grey between, placed to the nearest pixel, so they stair-step along their
  // length by up to half a pixel, and fine patterns alias: what OpenCV's ChArUco tutorial
  // photos show (a black square's edge there goes from 222 to 48 grey in one pixel). The factor
  // is odd, so each fine pixel is centred on its output pixel and the ground truth is that of
  // the camera as given.
  // 1 = off (default), 3, 5, 7 or 9; cost ~ factor^2.
  int downscale_factor = 1;
  // Each output pixel is the mean of the scene over the pixel's square: the box filter of an
  // ideal sensor pixel. Where a single target can be seen about a pixel (the usual case) that
  // mean is computed exactly, as the area of the pixel each print pixel covers. Elsewhere
  // (two targets within one 16 px block on screen, a print pixel smaller than about 1/8 image
  // pixel, a plane seen up to its horizon) it is sampled on a regular grid of supersample x
  // supersample points at u + (k + 0.5) / S - 0.5; a grid of S quantises coverage to 1/S along each
  // axis and could shift an edge almost aligned with the pixel grid by up to 1/(2S) px, so each
  // sampled pixel that holds an edge (its samples disagree, or a 4-neighbour has another grey)
  // is sampled again on a grid of edge_supersample. Larger is closer to exact and slower in
  // those regions only (cost ~ S^2). supersample: default 4, range 1..16; edge_supersample:
  // default 16, range supersample..64 (equal to supersample turns the second pass off).
  int supersample = 4;
  int edge_supersample = 16;

  // Throws InvalidArgument naming the first bad field (and target, shadow or occluder index).
  void validate() const;
};

}  // namespace waymark
