#include <waymark/maps/internal/map_build_problem.h>

#include <cmath>
#include <limits>

namespace waymark::internal {

double BuildProblem::observation_rms_px(const BuildObservation& o) const {
  const Rigid3 camera_from_marker =
      views[o.view].camera_from_map * markers[o.marker].map_from_marker;
  double sum_sq_px2 = 0;
  for (std::size_t c = 0; c < 4; ++c) {
    const auto projected =
        camera.project(camera_from_marker * markers[o.marker].corners_in_marker[c]);
    if (!projected) return std::numeric_limits<double>::infinity();
    sum_sq_px2 += (*projected - o.corners_px[c]).squaredNorm();
  }
  return std::sqrt(sum_sq_px2 / 4);
}

}  // namespace waymark::internal
