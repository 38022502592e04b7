#include <waymark/sim/internal/background.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace waymark::sim_internal {
namespace {

// Clutter: overlapping flat shapes (boxes at any angle, discs, triangles, bars) of random grey
// about the mean, the edges and corners a detector meets in a room. One shape per this many
// square pixels keeps the scene busy but leaves areas of calm.
constexpr double kPixelsPerShape = 1200.0;

cv::Mat clutter(const Background& background, int width, int height) {
  std::mt19937_64 rng(background.texture_seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  cv::Mat image(height, width, CV_8UC1, cv::Scalar(std::lround(background.grey)));
  const double max_size = 0.25 * std::min(width, height);
  const int shapes = static_cast<int>(std::ceil(width * height / kPixelsPerShape));
  constexpr int kShift = 4;  // sub-pixel vertices for OpenCV's drawing functions
  const auto fixed = [](const cv::Point2d& p) {
    return cv::Point(static_cast<int>(std::lround(p.x * (1 << kShift))),
                     static_cast<int>(std::lround(p.y * (1 << kShift))));
  };
  for (int i = 0; i < shapes; ++i) {
    const cv::Point2d centre(uniform(-0.05, 1.05) * width, uniform(-0.05, 1.05) * height);
    const double size = max_size * std::pow(uniform(0.02, 1.0), 2.0);  // many small, few large
    const double grey = std::clamp(background.grey + uniform(-110, 110), 0.0, 255.0);
    const cv::Scalar colour(grey);
    const double angle = uniform(0, std::numbers::pi);
    const int kind = static_cast<int>(uniform(0, 4));
    if (kind == 0 || kind == 2) {
      // A box (or a triangle: three of a polygon's vertices) at a random angle.
      const double aspect = uniform(0.2, 1.0);
      std::vector<cv::Point> corners;
      const int n = kind == 0 ? 4 : 3;
      for (int k = 0; k < n; ++k) {
        const double a = angle + 2 * std::numbers::pi * k / n + uniform(-0.3, 0.3);
        const double r = size * (k % 2 == 0 ? 1.0 : aspect);
        corners.push_back(fixed(centre + cv::Point2d(r * std::cos(a), r * std::sin(a))));
      }
      cv::fillConvexPoly(image, corners, colour, cv::LINE_AA, kShift);
    } else if (kind == 1) {
      cv::circle(image, fixed(centre), static_cast<int>(size * 0.5 * (1 << kShift)), colour,
                 cv::FILLED, cv::LINE_AA, kShift);
    } else {
      const cv::Point2d along(size * std::cos(angle), size * std::sin(angle));
      cv::line(image, fixed(centre - along), fixed(centre + along), colour,
               std::max(1, static_cast<int>(uniform(1, 6))), cv::LINE_AA, kShift);
    }
  }
  return image;
}

}  // namespace

cv::Mat render_background(const Background& background, int width, int height) {
  cv::Mat gray;
  switch (background.kind) {
    case Background::Kind::kUniform:
      return cv::Mat(height, width, CV_32F, cv::Scalar(background.grey));
    case Background::Kind::kTexture:
      gray = clutter(background, width, height);
      break;
    case Background::Kind::kImage:
      if (background.image.cols == width && background.image.rows == height) {
        gray = background.image;
      } else {
        const bool shrinking = background.image.cols > width;
        cv::resize(background.image, gray, cv::Size(width, height), 0, 0,
                   shrinking ? cv::INTER_AREA : cv::INTER_LINEAR);
      }
      break;
  }
  cv::Mat out;
  gray.convertTo(out, CV_32F);
  return out;
}

}  // namespace waymark::sim_internal
