#pragma once
// The benchmark's problems: rendered frames with a board and exact ground truth, and frames
// without one (rendered clutter and natural photos), all reproducible from one seed.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include <waymark/boards/checkerboard.h>

#include "natural_photos.h"

namespace waymark::bench {

struct Frame {
  cv::Mat gray;        // CV_8UC1
  std::string source;  // "render #12 d=1.43m tilt=37deg" or the photo's file name
  // The inner corners in the board's printed order (index = row * cols + col); empty for a
  // frame without a board.
  std::vector<Eigen::Vector2d> truth_px;
  double min_square_px = 0;  // CheckerboardView::min_square_px; 0 without a board

  bool has_board() const { return !truth_px.empty(); }
};

struct BoardSetSpec {
  CheckerboardGrid grid;
  double square_m = 0.025;
  int width_px = 640;
  int height_px = 480;
  int count = 0;
  std::uint64_t seed = 0;
};

// `count` frames from sim's shared generator (sim/checkerboard_views.h), varied conditions:
// one board of `grid` with its checkered area in view at 0.3-3 m, 0-60 degrees tilt, any
// in-plane rotation, random lighting, blur, noise, JPEG, and backgrounds of clutter, `photos` or
// grey. Camera: 70 degrees horizontal field of view, no distortion.
std::vector<Frame> render_board_frames(const BoardSetSpec& spec,
                                       const std::vector<NaturalPhoto>& photos);

// Frames without a board at the given size: `rendered_count` rendered procedural backgrounds
// (with the same lighting/blur/noise variation as the board frames) followed by every photo in
// `photos`, converted to grey, scaled to cover the size and centre-cropped.
std::vector<Frame> make_empty_frames(int width_px, int height_px, int rendered_count,
                                     const std::vector<NaturalPhoto>& photos, std::uint64_t seed);

}  // namespace waymark::bench
