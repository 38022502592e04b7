// OpenCV's two checkerboard finders, configured as a careful user would for accuracy.

#include <algorithm>
#include <cmath>
#include <limits>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "method.h"

namespace waymark::bench {
namespace {

Corners to_corners(const std::vector<cv::Point2f>& points) {
  Corners corners;
  corners.reserve(points.size());
  for (const cv::Point2f& p : points) corners.emplace_back(p.x, p.y);
  return corners;
}

// The smallest distance between lattice neighbours in OpenCV's row-major output.
double min_neighbour_spacing_px(const std::vector<cv::Point2f>& points, int cols, int rows) {
  double best = std::numeric_limits<double>::infinity();
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const cv::Point2f& p = points[r * cols + c];
      if (c + 1 < cols) best = std::min(best, cv::norm(points[r * cols + c + 1] - p) * 1.0);
      if (r + 1 < rows) best = std::min(best, cv::norm(points[(r + 1) * cols + c] - p) * 1.0);
    }
  }
  return best;
}

// cornerSubPix's search window must stay inside the squares around a corner: the winSize of
// OpenCV's samples (11, i.e. a 23x23 window) reaches into the next squares of boards seen with
// squares under ~20 px and pulls their corners off, while a small window wastes the gradients of
// large squares. So the half-size follows the detected square size: half the smallest neighbour
// spacing, clamped to [2, 11]. Criteria: 30 iterations or a step under 0.001 px.
void refine_corners(const cv::Mat& gray, std::vector<cv::Point2f>& points, int cols, int rows) {
  const double spacing_px = min_neighbour_spacing_px(points, cols, rows);
  const int half = std::clamp(static_cast<int>(std::floor(0.5 * spacing_px)), 2, 11);
  cv::cornerSubPix(gray, points, cv::Size(half, half), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 0.001));
}

}  // namespace

Method opencv_classic_method(bool fast_check) {
  const int flags = cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE |
                    (fast_check ? cv::CALIB_CB_FAST_CHECK : 0);
  Method method;
  method.name = fast_check ? "opencv_fast_check" : "opencv_classic";
  method.settings = std::string("cv::findChessboardCorners(ADAPTIVE_THRESH|NORMALIZE_IMAGE") +
                    (fast_check ? "|FAST_CHECK" : "") +
                    ") + cv::cornerSubPix(half-window = clamp(floor(min corner spacing / 2), 2, "
                    "11) px, zero zone none, 30 iterations or 0.001 px)";
  method.for_grid = [flags](const CheckerboardGrid& grid) -> std::optional<DetectFn> {
    return DetectFn([flags, grid](const cv::Mat& gray) -> std::optional<Corners> {
      std::vector<cv::Point2f> points;
      if (!cv::findChessboardCorners(gray, cv::Size(grid.cols, grid.rows), points, flags)) {
        return std::nullopt;
      }
      refine_corners(gray, points, grid.cols, grid.rows);
      return to_corners(points);
    });
  };
  return method;
}

Method opencv_sb_method() {
  // EXHAUSTIVE widens the search (fewer misses on small, tilted boards) and ACCURACY refines on
  // an upsampled image; together they are SB at its most accurate, at a cost in time.
  const int flags = cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_EXHAUSTIVE | cv::CALIB_CB_ACCURACY;
  Method method;
  method.name = "opencv_sb";
  method.settings = "cv::findChessboardCornersSB(NORMALIZE_IMAGE|EXHAUSTIVE|ACCURACY)";
  method.for_grid = [flags](const CheckerboardGrid& grid) -> std::optional<DetectFn> {
    return DetectFn([flags, grid](const cv::Mat& gray) -> std::optional<Corners> {
      std::vector<cv::Point2f> points;
      if (!cv::findChessboardCornersSB(gray, cv::Size(grid.cols, grid.rows), points, flags)) {
        return std::nullopt;
      }
      return to_corners(points);
    });
  };
  return method;
}

}  // namespace waymark::bench
