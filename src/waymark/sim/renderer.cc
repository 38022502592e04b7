#include <waymark/sim/renderer.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <opencv2/imgproc.hpp>

#include <waymark/sim/internal/background.h>
#include <waymark/sim/internal/image_effects.h>
#include <waymark/sim/internal/pixel_sampler.h>
#include <waymark/sim/internal/placed_target.h>
#include <waymark/sim/internal/ray_grid.h>

namespace waymark {
namespace {

using sim_internal::PlacedTarget;
using sim_internal::RayGrid;

// Which targets may be seen in each block of RayGrid::kBlockPx^2 pixels: a target is listed
// when the footprint of the block on its plane, padded, overlaps its print. Only listed blocks
// are traced; the rest of the image is background.
class BlockTargets {
 public:
  BlockTargets(const RayGrid& grid, const std::vector<PlacedTarget>& targets)
      : blocks_x_(grid.blocks_x()),
        lists_(static_cast<std::size_t>(grid.blocks_x()) * grid.blocks_y()) {
    for (int t = 0; t < static_cast<int>(targets.size()); ++t) {
      if (!targets[t].front_facing()) continue;
      for (int by = 0; by < grid.blocks_y(); ++by) {
        for (int bx = 0; bx < grid.blocks_x(); ++bx) {
          if (may_see(grid, bx, by, targets[t])) lists_[by * blocks_x_ + bx].push_back(t);
        }
      }
    }
  }

  const std::vector<int>& at(int bx, int by) const { return lists_[by * blocks_x_ + bx]; }

 private:
  static bool may_see(const RayGrid& grid, int bx, int by, const PlacedTarget& target) {
    double lo_c = std::numeric_limits<double>::infinity(), hi_c = -lo_c;
    double lo_r = lo_c, hi_r = -lo_c;
    for (int corner = 0; corner < 4; ++corner) {
      const Eigen::Vector2d& n = grid.block_corner(bx + corner % 2, by + corner / 2);
      const Eigen::Vector3d h = target.print_from_normalized() * Eigen::Vector3d(n.x(), n.y(), 1);
      // A block that reaches the plane's horizon maps to an unbounded footprint: trace it.
      if (!(h.z() > 0)) return true;
      lo_c = std::min(lo_c, h.x() / h.z());
      hi_c = std::max(hi_c, h.x() / h.z());
      lo_r = std::min(lo_r, h.y() / h.z());
      hi_r = std::max(hi_r, h.y() / h.z());
    }
    // Under a lens the block's sides are slightly curved on the plane; a quarter of the
    // footprint's extent plus a print pixel covers that many times over.
    const double pad = 0.25 * std::max(hi_c - lo_c, hi_r - lo_r) + 1;
    return hi_c + pad >= 0 && lo_c - pad <= target.cols() && hi_r + pad >= 0 &&
           lo_r - pad <= target.rows();
  }

  int blocks_x_;
  std::vector<std::vector<int>> lists_;
};

// The corners of pixel (u, v) of block (bx, by), from the block's RayGrid corner array.
sim_internal::PixelCorners corners_of(const Eigen::Vector2d* block, int bx, int by, int u, int v) {
  const int i =
      (v - by * RayGrid::kBlockPx) * RayGrid::kCornerStride + (u - bx * RayGrid::kBlockPx);
  return {block[i], block[i + 1], block[i + RayGrid::kCornerStride],
          block[i + RayGrid::kCornerStride + 1]};
}

// What trace_targets knows of a pixel after its first pass.
enum PixelState : std::uint8_t {
  kBackground = 0,  // no target listed: the background as it is
  kExact,           // the exact mean: final
  kSampledUniform,  // the base grid's mean, all samples alike
  kSampledMixed,    // the base grid's mean, samples disagreed: an edge
};

// Whether sampled pixel (u, v) holds an edge: its samples disagreed, or a 4-neighbour has
// another grey (then an edge passes between the two pixels' samples, possibly inside this
// pixel where its own grid missed it).
bool holds_edge(const cv::Mat& value, const cv::Mat& state, int u, int v) {
  if (state.at<std::uint8_t>(v, u) == kSampledMixed) return true;
  const float centre = value.at<float>(v, u);
  return (u > 0 && value.at<float>(v, u - 1) != centre) ||
         (u + 1 < value.cols && value.at<float>(v, u + 1) != centre) ||
         (v > 0 && value.at<float>(v - 1, u) != centre) ||
         (v + 1 < value.rows && value.at<float>(v + 1, u) != centre);
}

// Traces the targets into `image`, which holds the background. A pixel where one target is
// listed gets the exact mean; elsewhere (overlapping targets, prints much finer than the image)
// the base grid, and then the edge grid wherever that base grid saw an edge.
void trace_targets(const Scene& scene, const std::vector<PlacedTarget>& targets, cv::Mat& image) {
  const RayGrid grid(scene.camera);
  const BlockTargets blocks(grid, targets);
  const sim_internal::PixelSampler sampler(targets);
  cv::Mat state(image.size(), CV_8UC1, cv::Scalar(kBackground));
  std::vector<Eigen::Vector2d> block_corners(RayGrid::kCornerStride * RayGrid::kCornerStride);
  std::vector<std::uint8_t> block_sampled(
      static_cast<std::size_t>(grid.blocks_x()) * grid.blocks_y(), 0);
  // Visits the pixels of the blocks for which `wanted` holds.
  const auto for_each_pixel = [&](const auto& wanted, const auto& visit) {
    for (int by = 0; by < grid.blocks_y(); ++by) {
      for (int bx = 0; bx < grid.blocks_x(); ++bx) {
        const std::vector<int>& listed = blocks.at(bx, by);
        if (listed.empty() || !wanted(bx, by)) continue;
        grid.fill_pixel_corners(bx, by, block_corners.data());
        const int v_end = std::min((by + 1) * RayGrid::kBlockPx, image.rows);
        const int u_end = std::min((bx + 1) * RayGrid::kBlockPx, image.cols);
        for (int v = by * RayGrid::kBlockPx; v < v_end; ++v) {
          for (int u = bx * RayGrid::kBlockPx; u < u_end; ++u) {
            visit(u, v, corners_of(block_corners.data(), bx, by, u, v), listed, bx, by);
          }
        }
      }
    }
  };

  bool any_sampled = false;
  for_each_pixel([](int, int) { return true; },
                 [&](int u, int v, const sim_internal::PixelCorners& pixel,
                     const std::vector<int>& listed, int bx, int by) {
                   const float behind = image.at<float>(v, u);
                   if (listed.size() == 1) {
                     if (const auto exact = sampler.exact_mean(pixel, listed.front(), behind)) {
                       image.at<float>(v, u) = *exact;
                       state.at<std::uint8_t>(v, u) = kExact;
                       return;
                     }
                   }
                   bool mixed = false;
                   image.at<float>(v, u) =
                       sampler.sample_grid(pixel, listed, behind, scene.supersample, mixed);
                   state.at<std::uint8_t>(v, u) = mixed ? kSampledMixed : kSampledUniform;
                   block_sampled[by * grid.blocks_x() + bx] = 1;
                   any_sampled = true;
                 });
  if (!any_sampled || scene.edge_supersample == scene.supersample) return;

  const cv::Mat base = image.clone();
  // The background where pass 1 has drawn over it; a uniform one needs no copy.
  const bool uniform = scene.background.kind == Background::Kind::kUniform;
  const cv::Mat background =
      uniform ? cv::Mat()
              : sim_internal::render_background(scene.background, image.cols, image.rows);
  const float grey = static_cast<float>(scene.background.grey);
  for_each_pixel([&](int bx, int by) { return block_sampled[by * grid.blocks_x() + bx] != 0; },
                 [&](int u, int v, const sim_internal::PixelCorners& pixel,
                     const std::vector<int>& listed, int, int) {
                   if (state.at<std::uint8_t>(v, u) == kExact || !holds_edge(base, state, u, v))
                     return;
                   bool mixed = false;
                   image.at<float>(v, u) = sampler.sample_grid(
                       pixel, listed, uniform ? grey : background.at<float>(v, u),
                       scene.edge_supersample, mixed);
                 });
}

// Multiplies the lit image by each shadow's factor over the shadow's anti-aliased coverage.
void apply_shadows(const std::vector<Shadow>& shadows, cv::Mat& image) {
  constexpr int kShift = 8;  // vertices to 1/256 px, as the occluders
  for (const Shadow& shadow : shadows) {
    std::vector<cv::Point> polygon;
    for (const Eigen::Vector2d& p : shadow.polygon_px) {
      polygon.emplace_back(static_cast<int>(std::lround(p.x() * (1 << kShift))),
                           static_cast<int>(std::lround(p.y() * (1 << kShift))));
    }
    cv::Mat coverage(image.size(), CV_8UC1, cv::Scalar(0));
    cv::fillPoly(coverage, std::vector<std::vector<cv::Point>>{polygon}, cv::Scalar(255),
                 cv::LINE_AA, kShift);
    const float dim = static_cast<float>(1 - shadow.factor) / 255.0f;
    for (int v = 0; v < image.rows; ++v) {
      float* row = image.ptr<float>(v);
      const std::uint8_t* cover = coverage.ptr<std::uint8_t>(v);
      for (int u = 0; u < image.cols; ++u) row[u] *= 1.0f - dim * cover[u];
    }
  }
}

TargetTruth truth_of(const Scene& scene, const std::vector<PlacedTarget>& targets, int index) {
  const SceneTarget& target = scene.targets[index];
  const Camera& camera = scene.camera;
  TargetTruth truth;
  truth.name = target.name;
  truth.camera_from_target = target.camera_from_target;
  for (const Eigen::Vector3d& keypoint : target.print.keypoints_in_target) {
    const Eigen::Vector3d in_camera = target.camera_from_target * keypoint;
    const std::optional<Eigen::Vector2d> pixel = camera.project(in_camera);
    if (!pixel) {
      truth.keypoints_px.emplace_back(std::numeric_limits<double>::quiet_NaN(),
                                      std::numeric_limits<double>::quiet_NaN());
      truth.keypoint_visible.push_back(false);
      continue;
    }
    truth.keypoints_px.push_back(*pixel);
    bool visible = targets[index].front_facing() && pixel->x() >= -0.5 &&
                   pixel->x() < camera.width_px() - 0.5 && pixel->y() >= -0.5 &&
                   pixel->y() < camera.height_px() - 0.5;
    for (const Occluder& occluder : scene.occluders) {
      visible = visible && !occluder.contains(*pixel);
    }
    // Hidden when another target meets the keypoint's ray nearer to the camera.
    const Eigen::Vector2d normalized = in_camera.head<2>() / in_camera.z();
    for (int other = 0; visible && other < static_cast<int>(targets.size()); ++other) {
      float grey;
      double inverse_depth;
      if (other != index && targets[other].hit(normalized, grey, inverse_depth) &&
          inverse_depth > 1.0 / in_camera.z()) {
        visible = false;
      }
    }
    truth.keypoint_visible.push_back(visible);
  }
  return truth;
}

// Steps 1-5 of scene.h: the image the optics form, before the sensor's noise (CV_32F).
cv::Mat render_optics(const Scene& scene, const std::vector<PlacedTarget>& targets) {
  cv::Mat image = sim_internal::render_background(scene.background, scene.camera.width_px(),
                                                  scene.camera.height_px());
  if (!targets.empty()) trace_targets(scene, targets, image);
  sim_internal::apply_lighting(scene.lighting, image);
  apply_shadows(scene.shadows, image);
  sim_internal::paint_occluders(scene.occluders, image);
  sim_internal::apply_blur(scene.blur, image);
  return image;
}

// The scene at `factor` times its camera's resolution (Scene::downscale_factor): every
// image-space field in the fine pixels, whose centres u' map to (u' + 0.5) / factor - 0.5.
Scene fine_scene(const Scene& scene, int factor) {
  Scene fine = scene;
  fine.camera = scene.camera.scaled(factor);
  const auto to_fine = [factor](Eigen::Vector2d& p) { p = (p.array() + 0.5) * factor - 0.5; };
  for (Shadow& shadow : fine.shadows) {
    std::for_each(shadow.polygon_px.begin(), shadow.polygon_px.end(), to_fine);
  }
  for (Occluder& occluder : fine.occluders) {
    std::for_each(occluder.polygon_px.begin(), occluder.polygon_px.end(), to_fine);
  }
  to_fine(fine.lighting.specular_centre_px);
  fine.lighting.specular_radius_px *= factor;
  fine.blur.gaussian_sigma_px *= factor;
  fine.blur.motion_length_px *= factor;
  // The clutter is drawn for the camera's image (its density is per image pixel) and enlarged.
  if (scene.background.kind == Background::Kind::kTexture) {
    fine.background.kind = Background::Kind::kImage;
    sim_internal::render_background(scene.background, scene.camera.width_px(),
                                    scene.camera.height_px())
        .convertTo(fine.background.image, CV_8UC1);
  }
  return fine;
}

// Each pixel of the camera's image is the fine pixel at its centre: with an odd factor, fine
// pixel (u * factor + (factor - 1) / 2) is centred exactly on pixel u.
cv::Mat nearest_downscale(const cv::Mat& fine, int factor, int width, int height) {
  cv::Mat out(height, width, CV_32F);
  const int offset = (factor - 1) / 2;
  for (int v = 0; v < height; ++v) {
    const float* row = fine.ptr<float>(v * factor + offset);
    float* target = out.ptr<float>(v);
    for (int u = 0; u < width; ++u) target[u] = row[u * factor + offset];
  }
  return out;
}

}  // namespace

RenderedImage render(const Scene& scene, std::uint64_t seed) {
  scene.validate();
  const int width = scene.camera.width_px();
  const int height = scene.camera.height_px();
  std::vector<PlacedTarget> targets;
  targets.reserve(scene.targets.size());
  for (const SceneTarget& target : scene.targets) targets.emplace_back(target);

  const int factor = scene.downscale_factor;
  cv::Mat image = factor == 1 ? render_optics(scene, targets)
                              : nearest_downscale(render_optics(fine_scene(scene, factor), targets),
                                                  factor, width, height);
  sim_internal::add_noise(scene.noise_sigma_grey, seed, image);
  sim_internal::apply_sharpening(scene.sharpening, image);

  RenderedImage rendered;
  rendered.gray = sim_internal::quantize(image);
  if (scene.jpeg_quality > 0) {
    rendered.gray = sim_internal::jpeg_round_trip(rendered.gray, scene.jpeg_quality);
  }
  for (int i = 0; i < static_cast<int>(scene.targets.size()); ++i) {
    rendered.truth.push_back(truth_of(scene, targets, i));
  }
  return rendered;
}

}  // namespace waymark
