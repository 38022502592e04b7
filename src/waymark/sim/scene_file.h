#pragma once
// Scene files: a YAML description of a Scene (sim/scene.h) and a sequence of frames, which
// `waymark render scene.yaml -o DIR` turns into DIR/frame_0000.png ... and
// DIR/ground_truth.json. examples/scenes/ holds examples; examples/scenes/README.md repeats
// this schema with a worked example.
//
// Schema (units in the names; every field optional unless marked REQUIRED; an unknown field is
// an error, so a typo cannot silently fall back to a default):
//
//   camera:                        REQUIRED, the pinhole + OpenCV distortion model
//     fx: 600                      REQUIRED, px
//     fy: 600                      REQUIRED, px
//     cx: 319.5                    REQUIRED, px ((0,0) is the centre of the top-left pixel)
//     cy: 239.5                    REQUIRED, px
//     width: 640                   REQUIRED, px
//     height: 480                  REQUIRED, px
//     distortion: [k1, k2, p1, p2, k3]   OpenCV order, 4, 5 or 8 numbers; default none
//   targets:                       REQUIRED, a list (may be empty)
//     - name: board                REQUIRED, unique; names the target in the ground truth
//       spec: checkerboard:9x6:25mm   REQUIRED, sim/target_print_from_spec.h lists the forms;
//                                  or a board file (sim/board_file.h), board.yaml, its path
//                                  relative to the scene file's folder
//       pose:                      REQUIRED, camera_from_target (target frame: origin at its
//                                  centre, x right, y up, z out of the printed face)
//         translation_m: [0, 0, 0.6]   REQUIRED, the target's centre in the camera frame, m
//         rpy_deg: [180, 0, 0]     roll, pitch, yaw in degrees, R = Rz(yaw) Ry(pitch) Rx(roll);
//                                  [180, 0, 0] faces the camera upright
//         rvec: [3.1416, 0, 0]     or a rotation vector (rad); exactly one of rpy_deg, rvec
//   background:                    default uniform grey 128
//     kind: uniform | texture | image   REQUIRED in a background
//     grey: 128                    uniform: its grey; texture: the clutter's mean grey
//     seed: 1                      texture only: which clutter
//     path: photo.png              image only, REQUIRED there; relative to the scene file
//   lighting:                      Lighting in sim/scene.h; defaults leave the print as is
//     gain: 1
//     offset_grey: 0
//     gradient: [0, 0]             fractional rise of the light across the image in x, y
//     contrast: 1
//     specular:                    a glossy hot spot
//       centre_px: [320, 200]      REQUIRED in a specular
//       radius_px: 50
//       peak_grey: 200             REQUIRED in a specular
//   blur: {gaussian_sigma_px: 0, motion_length_px: 0, motion_angle_deg: 0}
//   noise_sigma_grey: 0            Gaussian sensor noise, grey levels
//   sharpening:                    a phone's unsharp mask after the noise; default none
//     amount: 0.8                  REQUIRED in a sharpening; 0 = off
//     radius_px: 1                 the Gaussian's standard deviation, px
//   occluders:                     each exactly one of polygon_px, circle, rectangle
//     - polygon_px: [[10, 10], [80, 20], [40, 90]]
//       grey: 40                   REQUIRED, 0..255
//     - circle: {centre_px: [300, 200], radius_px: 30}
//       grey: 200
//     - rectangle: {min_px: [0, 0], max_px: [50, 480]}
//       grey: 0
//   jpeg_quality: 0                1..100 compresses each frame; 0 = off
//   downscale_factor: 1            Scene::downscale_factor (odd): render finer, shrink by
//                                  nearest neighbour (stair-stepped edges, aliasing); 1 = off
//   supersample: 4                 Scene::supersample
//   edge_supersample: 16           Scene::edge_supersample
//   seed: 1                        frame i is rendered with seed + i (sensor noise)
//   frames:                        default one frame with the poses above
//     - {}                         a frame with the poses above
//     - poses:                     a frame that moves some targets, by name
//         board: {translation_m: [0.05, 0, 0.7], rpy_deg: [170, 10, 0]}
//
// ground_truth.json:
//   {"scene": "<scene file>", "image_width": W, "image_height": H, "frames": [
//     {"index": 0, "image": "frame_0000.png", "seed": 1, "targets": [
//       {"name": "board", "keypoints_px": [[x, y], ...], "keypoint_visible": [true, ...],
//        "rvec": [rx, ry, rz], "tvec_m": [x, y, z]}]}]}
// keypoints_px are Camera::project of the target's keypoints (null for a keypoint behind the
// camera) in the target's keypoint order; rvec/tvec_m are camera_from_target as OpenCV's
// solvePnP gives it.

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <waymark/core/rigid3.h>
#include <waymark/sim/scene.h>

namespace waymark {

struct SceneSequence {
  Scene scene;  // frame defaults: every target at its `pose`
  // Per frame, the targets it moves (by name) and where to. Never empty after loading.
  std::vector<std::map<std::string, Rigid3>> frame_poses;
  std::uint64_t seed = 1;

  int frame_count() const { return static_cast<int>(frame_poses.size()); }
  // The scene of frame `index` (0-based): the defaults with that frame's poses applied.
  Scene frame(int index) const;
  std::uint64_t frame_seed(int index) const { return seed + static_cast<std::uint64_t>(index); }
};

// Reads a scene file. Throws IoError when it cannot be read (or a background image cannot be
// loaded), FormatError "FILE:LINE: FIELD: ..." for bad YAML, an unknown or missing field or a
// bad value, InvalidArgument-derived messages rewrapped as FormatError with the line.
SceneSequence load_scene_file(const std::filesystem::path& path);

// The same from YAML text; `file_name` names it in errors and relative paths (a background
// image) are taken from `base_folder`.
SceneSequence parse_scene_yaml(const std::string& yaml, const std::string& file_name,
                               const std::filesystem::path& base_folder);

struct RenderSummary {
  int frames = 0;
  std::filesystem::path ground_truth;  // out_folder / "ground_truth.json"
};

// Renders every frame of the scene file into out_folder (created if missing) as
// frame_0000.png, frame_0001.png, ... and writes ground_truth.json. Every frame's scene is
// checked before the first file is written, and each file is written to a temporary file and
// renamed into place, so a failed run leaves no half-written file over an old one. `seed`
// overrides the file's seed.
RenderSummary render_scene_file(const std::filesystem::path& scene_path,
                                const std::filesystem::path& out_folder,
                                std::optional<std::uint64_t> seed = std::nullopt);

}  // namespace waymark
