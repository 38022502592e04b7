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
#include <opencv2/core/types.hpp>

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
// cv::aruco::detectMarkers + interpolateCornersCharuco, its corners then taken as follows.
enum class OpenCvCorners {
  // As interpolateCornersCharuco returns them. OpenCV 4.6 returns them 0.5 px right and down
  // of where they are in its own pixel-centre convention (measured here: a mean offset of
  // +0.50, +0.49 px on every view, which its cornerSubPix on the same corners does not show).
  kAsReturned,
  // The same, moved back by the half pixel: what a user who knows the offset gets.
  kHalfPixelCorrected,
  // The same followed by cv::cornerSubPix (5x5 window, OpenCV's tutorial termination), as the
  // issue names the peer.
  kCornerSubPix,
};
std::unique_ptr<CharucoMethod> opencv_charuco_method(const CharucoBoardSpec& board,
                                                     OpenCvCorners corners);
// cv::cornerSubPix as kCornerSubPix runs it (5x5 half-window, i.e. 11x11; 30 iterations or a
// step under 0.01 px, OpenCV's tutorial termination), in place: the peer's refinement, and the
// photos' check of waymark's corners (cornerSubPix started from them).
void opencv_corner_subpix(const cv::Mat& gray, std::vector<cv::Point2f>& corners);

// cv::aruco::calibrateCameraCharuco on the corners of each view (OpenCV's own; views with fewer
// than 6 corners are left out, as waymark leaves them out), with the same
// distortion model as waymark's default (k1 k2 p1 p2 k3). Returns fx, fy, cx, cy.
Eigen::Vector4d opencv_calibrate_charuco(const CharucoBoardSpec& board,
                                         const std::vector<CharucoCorners>& views,
                                         const cv::Size& image_size);

}  // namespace waymark::bench
