#include "charuco_methods.h"

#include <chrono>

#include <opencv2/aruco.hpp>
#include <opencv2/aruco/charuco.hpp>
#include <opencv2/imgproc.hpp>

#include <waymark/boards/board_detector.h>
#include <waymark/calib/calibration_view.h>
#include <waymark/core/error.h>
#include <waymark/core/image_view.h>

#include "statistics.h"

namespace waymark::bench {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

cv::Ptr<cv::aruco::CharucoBoard> opencv_board(const CharucoBoardSpec& board) {
  // The families the bench uses; OpenCV's dictionaries under their names.
  if (board.family != "aruco_6x6_250") {
    throw InvalidArgument("bench/boards: no OpenCV dictionary wired for " + board.family);
  }
  return cv::aruco::CharucoBoard::create(
      board.squares_x, board.squares_y, static_cast<float>(board.square_m),
      static_cast<float>(board.marker_m),
      cv::aruco::getPredefinedDictionary(cv::aruco::DICT_6X6_250));
}

class WaymarkMethod : public CharucoMethod {
 public:
  explicit WaymarkMethod(const CharucoBoardSpec& board) : detector_(board, options()) {}
  std::string name() const override { return "waymark"; }
  CharucoCorners detect(const cv::Mat& gray, int repeats) const override {
    CharucoCorners out;
    std::vector<double> times;
    BoardDetection detection;
    for (int r = 0; r < repeats; ++r) {
      const auto start = Clock::now();
      detection = detector_.detect(view_of(gray));
      times.push_back(ms_since(start));
    }
    for (const BoardPoint& p : detection.points) out.px_by_id[p.id] = p.px;
    out.ms = median(times);
    return out;
  }

 private:
  static BoardDetectorOptions options() {
    BoardDetectorOptions options;
    options.markers.threads = 1;
    return options;
  }
  BoardDetector detector_;
};

class OpenCvMethod : public CharucoMethod {
 public:
  OpenCvMethod(const CharucoBoardSpec& board, OpenCvCorners corners)
      : board_(opencv_board(board)), corners_(corners) {}
  std::string name() const override {
    switch (corners_) {
      case OpenCvCorners::kAsReturned:
        return "opencv interpolate";
      case OpenCvCorners::kHalfPixelCorrected:
        return "opencv interpolate - 0.5 px";
      case OpenCvCorners::kCornerSubPix:
        return "opencv interpolate + cornerSubPix";
    }
    return "opencv";
  }
  CharucoCorners detect(const cv::Mat& gray, int repeats) const override {
    CharucoCorners out;
    std::vector<double> times;
    std::vector<cv::Point2f> corners;
    std::vector<int> ids;
    for (int r = 0; r < repeats; ++r) {
      const auto start = Clock::now();
      std::vector<std::vector<cv::Point2f>> marker_corners;
      std::vector<int> marker_ids;
      corners.clear();
      ids.clear();
      cv::aruco::detectMarkers(gray, board_->dictionary, marker_corners, marker_ids);
      if (!marker_ids.empty()) {
        cv::aruco::interpolateCornersCharuco(marker_corners, marker_ids, gray, board_, corners,
                                             ids);
      }
      if (corners_ == OpenCvCorners::kCornerSubPix && !corners.empty()) {
        opencv_corner_subpix(gray, corners);
      }
      times.push_back(ms_since(start));
    }
    const double shift_px = corners_ == OpenCvCorners::kHalfPixelCorrected ? -0.5 : 0.0;
    for (std::size_t i = 0; i < ids.size(); ++i) {
      out.px_by_id[ids[i]] = Eigen::Vector2d(corners[i].x + shift_px, corners[i].y + shift_px);
    }
    out.ms = median(times);
    return out;
  }

 private:
  cv::Ptr<cv::aruco::CharucoBoard> board_;
  OpenCvCorners corners_;
};

}  // namespace

void opencv_corner_subpix(const cv::Mat& gray, std::vector<cv::Point2f>& corners) {
  cv::cornerSubPix(gray, corners, cv::Size(5, 5), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 30, 0.01));
}

std::unique_ptr<CharucoMethod> waymark_charuco_method(const CharucoBoardSpec& board) {
  return std::make_unique<WaymarkMethod>(board);
}

std::unique_ptr<CharucoMethod> opencv_charuco_method(const CharucoBoardSpec& board,
                                                     OpenCvCorners corners) {
  return std::make_unique<OpenCvMethod>(board, corners);
}

Eigen::Vector4d opencv_calibrate_charuco(const CharucoBoardSpec& board,
                                         const std::vector<CharucoCorners>& views,
                                         const cv::Size& image_size) {
  const cv::Ptr<cv::aruco::CharucoBoard> opencv = opencv_board(board);
  std::vector<cv::Mat> all_corners, all_ids;
  for (const CharucoCorners& view : views) {
    if (static_cast<int>(view.px_by_id.size()) < kMinCalibrationViewPoints) continue;
    cv::Mat corners(static_cast<int>(view.px_by_id.size()), 1, CV_32FC2);
    cv::Mat ids(static_cast<int>(view.px_by_id.size()), 1, CV_32SC1);
    int row = 0;
    for (const auto& [id, px] : view.px_by_id) {
      corners.at<cv::Vec2f>(row) =
          cv::Vec2f(static_cast<float>(px.x()), static_cast<float>(px.y()));
      ids.at<int>(row) = id;
      ++row;
    }
    all_corners.push_back(corners);
    all_ids.push_back(ids);
  }
  cv::Mat camera_matrix, distortion;
  std::vector<cv::Mat> rvecs, tvecs;
  // Flags 0: k1 k2 p1 p2 k3, waymark's default model; the same termination as waymark's fit.
  cv::aruco::calibrateCameraCharuco(
      all_corners, all_ids, opencv, image_size, camera_matrix, distortion, rvecs, tvecs, 0,
      cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 30, 1e-10));
  return {camera_matrix.at<double>(0, 0), camera_matrix.at<double>(1, 1),
          camera_matrix.at<double>(0, 2), camera_matrix.at<double>(1, 2)};
}

}  // namespace waymark::bench
