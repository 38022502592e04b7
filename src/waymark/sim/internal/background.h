#pragma once
// The reflectance image of what lies behind the targets (Scene::background), at the camera's
// pixel resolution.

#include <opencv2/core/mat.hpp>

#include <waymark/sim/scene.h>

namespace waymark::sim_internal {

// CV_32F, width x height, grey levels 0..255. The texture depends only on the background's
// fields and the size, never on the render seed.
cv::Mat render_background(const Background& background, int width, int height);

}  // namespace waymark::sim_internal
