#pragma once
// The ChArUco corner finders compared, wrapped alike: corners by OpenCV's corner id (waymark's
// ids are OpenCV's, boards/marker_board.h) in pixel-centre coordinates (both libraries'
// convention), and the time one detection took.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include <waymark/boards/charuco_print.h>

namespace waymark::bench {

struct CharucoCorners {
  std::map<int, Eigen::Vector2d> px_by_id;
  double ms = 0;  // median over the repeats
};

class CharucoMethod {
 public:
  virtual ~CharucoMethod() = default;
  virtual std::string name() const = 0;
  // `repeats` >= 1 timed runs on the same image; the corners are those of the last.
  virtual CharucoCorners detect(const cv::Mat& gray, int repeats) const = 0;
};

// waymark's BoardDetector, single-threaded.
std::unique_ptr<CharucoMethod> waymark_charuco_method(const CharucoBoardSpec& board);
// cv::aruco::detectMarkers + interpolateCornersCharuco (which refines each corner with its own
// cornerSubPix), and with `extra_subpix` a further cv::cornerSubPix (5x5 window, OpenCV's
// tutorial settings) as the issue names the peer.
std::unique_ptr<CharucoMethod> opencv_charuco_method(const CharucoBoardSpec& board,
                                                     bool extra_subpix);

// cv::aruco::calibrateCameraCharuco on the corners of each view (OpenCV's own; views with fewer
// than 6 corners are left out, as waymark leaves them out), with the same
// distortion model as waymark's default (k1 k2 p1 p2 k3). Returns fx, fy, cx, cy.
Eigen::Vector4d opencv_calibrate_charuco(const CharucoBoardSpec& board,
                                         const std::vector<CharucoCorners>& views,
                                         const cv::Size& image_size);

}  // namespace waymark::bench
