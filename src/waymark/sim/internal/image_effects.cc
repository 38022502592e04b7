#include <waymark/sim/internal/image_effects.h>

#include <cmath>
#include <numbers>
#include <random>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <waymark/core/error.h>

namespace waymark::sim_internal {
namespace {

// A normalised kernel spreading each point evenly along a segment of `length_px` through its
// centre: sub-steps along the segment splatted bilinearly, so a streak of any length and angle
// has the exact weight and stays centred (the kernel is point-symmetric).
cv::Mat motion_kernel(double length_px, double angle_deg) {
  const double angle = angle_deg * std::numbers::pi / 180.0;
  const double dx = std::cos(angle);
  const double dy = std::sin(angle);
  const int half = static_cast<int>(std::ceil(0.5 * length_px)) + 1;
  cv::Mat kernel(2 * half + 1, 2 * half + 1, CV_32F, cv::Scalar(0));
  const int steps = std::max(2, static_cast<int>(std::ceil(length_px * 8)));
  for (int i = 0; i < steps; ++i) {
    // Steps at the centres of `steps` equal pieces of the segment, symmetric about 0.
    const double t = ((i + 0.5) / steps - 0.5) * length_px;
    const double x = half + t * dx;
    const double y = half + t * dy;
    const int x0 = static_cast<int>(std::floor(x));
    const int y0 = static_cast<int>(std::floor(y));
    const float fx = static_cast<float>(x - x0);
    const float fy = static_cast<float>(y - y0);
    kernel.at<float>(y0, x0) += (1 - fx) * (1 - fy);
    kernel.at<float>(y0, x0 + 1) += fx * (1 - fy);
    kernel.at<float>(y0 + 1, x0) += (1 - fx) * fy;
    kernel.at<float>(y0 + 1, x0 + 1) += fx * fy;
  }
  return kernel / cv::sum(kernel)[0];
}

}  // namespace

void apply_lighting(const Lighting& lighting, cv::Mat& image) {
  const int width = image.cols;
  const int height = image.rows;
  const bool specular = lighting.specular_peak_grey > 0;
  const double inv_two_var = 1.0 / (2 * lighting.specular_radius_px * lighting.specular_radius_px);
  const double x_scale = width > 1 ? 1.0 / (width - 1) : 0.0;
  const double y_scale = height > 1 ? 1.0 / (height - 1) : 0.0;
  for (int v = 0; v < height; ++v) {
    float* row = image.ptr<float>(v);
    const double gain_row = 1 + lighting.gradient.y() * (v * y_scale - 0.5);
    const double sy = v - lighting.specular_centre_px.y();
    for (int u = 0; u < width; ++u) {
      const double light =
          std::max(0.0, lighting.gain * (gain_row + lighting.gradient.x() * (u * x_scale - 0.5)));
      double out = light * (127.5 + lighting.contrast * (row[u] - 127.5)) + lighting.offset_grey;
      if (specular) {
        const double sx = u - lighting.specular_centre_px.x();
        out += lighting.specular_peak_grey * std::exp(-(sx * sx + sy * sy) * inv_two_var);
      }
      row[u] = static_cast<float>(out);
    }
  }
}

void paint_occluders(const std::vector<Occluder>& occluders, cv::Mat& image) {
  constexpr int kShift = 8;  // vertices to 1/256 px
  for (const Occluder& occluder : occluders) {
    std::vector<cv::Point> polygon;
    for (const auto& p : occluder.polygon_px) {
      polygon.emplace_back(static_cast<int>(std::lround(p.x() * (1 << kShift))),
                           static_cast<int>(std::lround(p.y() * (1 << kShift))));
    }
    cv::Mat coverage(image.size(), CV_8UC1, cv::Scalar(0));
    const std::vector<std::vector<cv::Point>> polygons{polygon};
    cv::fillPoly(coverage, polygons, cv::Scalar(255), cv::LINE_AA, kShift);
    const float grey = static_cast<float>(occluder.grey);
    for (int v = 0; v < image.rows; ++v) {
      float* row = image.ptr<float>(v);
      const std::uint8_t* cover = coverage.ptr<std::uint8_t>(v);
      for (int u = 0; u < image.cols; ++u) {
        const float a = cover[u] * (1.0f / 255.0f);
        row[u] = (1 - a) * row[u] + a * grey;
      }
    }
  }
}

void apply_blur(const Blur& blur, cv::Mat& image) {
  if (blur.gaussian_sigma_px > 0) {
    cv::GaussianBlur(image, image, cv::Size(0, 0), blur.gaussian_sigma_px, blur.gaussian_sigma_px,
                     cv::BORDER_REFLECT_101);
  }
  if (blur.motion_length_px > 0) {
    cv::filter2D(image, image, CV_32F, motion_kernel(blur.motion_length_px, blur.motion_angle_deg),
                 cv::Point(-1, -1), 0, cv::BORDER_REFLECT_101);
  }
}

void add_noise(double sigma_grey, std::uint64_t seed, cv::Mat& image) {
  if (!(sigma_grey > 0)) return;
  // Box-Muller on the two 32-bit halves of each 64-bit draw: two normals per draw, the same
  // numbers on every platform (std::normal_distribution's algorithm is the library's choice).
  std::mt19937_64 rng(seed);
  constexpr double kToUnit = 1.0 / 4294967296.0;  // 2^-32
  const auto next_pair = [&](double& a, double& b) {
    const std::uint64_t bits = rng();
    const double u1 = ((bits >> 32) + 0.5) * kToUnit;  // in (0, 1): log(u1) is finite
    const double u2 = ((bits & 0xffffffffu) + 0.5) * kToUnit;
    const double radius = sigma_grey * std::sqrt(-2.0 * std::log(u1));
    a = radius * std::cos(2 * std::numbers::pi * u2);
    b = radius * std::sin(2 * std::numbers::pi * u2);
  };
  double spare = 0;
  bool have_spare = false;
  for (int v = 0; v < image.rows; ++v) {
    float* row = image.ptr<float>(v);
    for (int u = 0; u < image.cols; ++u) {
      double n = spare;
      if (!have_spare) next_pair(n, spare);
      have_spare = !have_spare;
      row[u] += static_cast<float>(n);
    }
  }
}

void apply_sharpening(const Sharpening& sharpening, cv::Mat& image) {
  if (!(sharpening.amount > 0)) return;
  cv::Mat blurred;
  cv::GaussianBlur(image, blurred, cv::Size(0, 0), sharpening.radius_px, sharpening.radius_px,
                   cv::BORDER_REFLECT_101);
  cv::addWeighted(image, 1 + sharpening.amount, blurred, -sharpening.amount, 0, image);
}

cv::Mat quantize(const cv::Mat& image) {
  cv::Mat gray;
  image.convertTo(gray, CV_8UC1);  // rounds to nearest and saturates
  return gray;
}

cv::Mat jpeg_round_trip(const cv::Mat& gray, int quality) {
  std::vector<std::uint8_t> bytes;
  if (!cv::imencode(".jpg", gray, bytes, {cv::IMWRITE_JPEG_QUALITY, quality})) {
    throw IoError("the JPEG encoder failed on the rendered image");
  }
  cv::Mat decoded = cv::imdecode(bytes, cv::IMREAD_GRAYSCALE);
  if (decoded.empty()) throw IoError("the JPEG decoder failed on the rendered image");
  return decoded;
}

}  // namespace waymark::sim_internal
