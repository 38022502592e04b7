#pragma once
// Test helper (not installed): reading a rendered view at points of a marker's printed square,
// through OpenCV's homography of its four corners, independent of the generators' own.

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace waymark::test {

using Quad = std::array<Eigen::Vector2d, 4>;

// Where point (s, t) of a printed square (units of its side from its top-left corner, s along
// the top edge) lies in the image whose printed-square corners are `corners` (TL, TR, BR, BL).
inline Eigen::Vector2d square_point(const Quad& corners, double s, double t) {
  const std::vector<cv::Point2f> unit = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  std::vector<cv::Point2f> image;
  for (const Eigen::Vector2d& c : corners) image.emplace_back(c.x(), c.y());
  std::vector<cv::Point2f> out;
  cv::perspectiveTransform(std::vector<cv::Point2f>{cv::Point2f(s, t)}, out,
                           cv::getPerspectiveTransform(unit, image));
  return {out[0].x, out[0].y};
}

// The grey of the pixel nearest to `p`.
inline int grey_at(const cv::Mat& gray, const Eigen::Vector2d& p) {
  return gray.at<std::uint8_t>(static_cast<int>(std::lround(p.y())),
                               static_cast<int>(std::lround(p.x())));
}

}  // namespace waymark::test
