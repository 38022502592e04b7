#include "frame_set.h"

#include <sstream>

#include <waymark/sim/checkerboard_views.h>

namespace waymark::bench {
namespace {

CheckerboardViewSpec view_spec(const CheckerboardGrid& grid, double square_m, int width_px,
                               int height_px) {
  CheckerboardViewSpec spec;
  spec.grid = grid;
  spec.square_m = square_m;
  spec.width_px = width_px;
  spec.height_px = height_px;
  spec.conditions = CheckerboardViewSpec::Conditions::kVaried;
  return spec;
}

}  // namespace

std::vector<Frame> render_board_frames(const BoardSetSpec& spec,
                                       const std::vector<NaturalPhoto>& photos) {
  CheckerboardViewSpec views = view_spec(spec.grid, spec.square_m, spec.width_px, spec.height_px);
  for (const NaturalPhoto& photo : photos) views.background_photos.push_back(photo.gray);
  std::vector<Frame> frames;
  for (int i = 0; i < spec.count; ++i) {
    CheckerboardView view =
        random_checkerboard_view(views, spec.seed + static_cast<std::uint64_t>(i));
    Frame frame;
    frame.gray = view.rendered.gray;
    frame.truth_px = view.rendered.truth.front().keypoints_px;
    frame.min_square_px = view.min_square_px;
    std::ostringstream source;
    source << "render #" << i << " d=" << view.distance_m << "m tilt=" << view.tilt_deg << "deg";
    frame.source = source.str();
    frames.push_back(std::move(frame));
  }
  return frames;
}

std::vector<Frame> make_empty_frames(int width_px, int height_px, int rendered_count,
                                     const std::vector<NaturalPhoto>& photos, std::uint64_t seed) {
  const CheckerboardViewSpec views = view_spec(CheckerboardGrid{9, 6}, 0.025, width_px, height_px);
  std::vector<Frame> frames;
  for (int i = 0; i < rendered_count; ++i) {
    Frame frame;
    frame.gray = random_empty_view(views, seed + static_cast<std::uint64_t>(i));
    frame.source = "rendered clutter #" + std::to_string(i);
    frames.push_back(std::move(frame));
  }
  for (const NaturalPhoto& photo : photos) {
    Frame frame;
    frame.gray = cover_crop(photo.gray, width_px, height_px);
    frame.source = photo.name;
    frames.push_back(std::move(frame));
  }
  return frames;
}

}  // namespace waymark::bench
