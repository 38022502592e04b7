// Section 3: ChArUco corners on OpenCV's tutorial photos of its printed 5x7 board. No truth
// exists there, so the section reports what can be measured without one: which corners each
// method finds, how far waymark's are from OpenCV's and from cv::cornerSubPix started from them,
// how well a homography fits each method's corners, and the board's geometry as the photo shows
// it.

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <vector>

#include <opencv2/calib3d.hpp>

#include <waymark/boards/board_detector.h>
#include <waymark/boards/marker_board.h>
#include <waymark/core/image_view.h>

#include "charuco_methods.h"
#include "charuco_photos.h"
#include "sections.h"
#include "statistics.h"

namespace waymark::bench {
namespace {

// Fewer corners than this leave a homography (8 unknowns) with too few residuals to say much.
constexpr int kMinHomographyCorners = 8;

// OpenCV's tutorial board as its tutorial creates it: CharucoBoard::create(5, 7, 0.04f, 0.02f,
// DICT_6X6_250). The photos agree (check_board, bench/README.md): OpenCV finds all 24 corners of
// this board on choriginal, and through their homography waymark's 17 markers measure 19.84 mm
// with centres within 1.03 mm of this layout's.
CharucoBoardSpec tutorial_board() {
  CharucoBoardSpec board;
  board.squares_x = 5;
  board.squares_y = 7;
  board.square_m = 0.04;
  board.marker_m = 0.02;
  board.family = "aruco_6x6_250";
  return board;
}

std::vector<int> ids_of(const CharucoCorners& corners) {
  std::vector<int> ids;
  for (const auto& [id, px] : corners.px_by_id) ids.push_back(id);
  return ids;
}

std::vector<int> ids_only_in(const CharucoCorners& a, const CharucoCorners& b) {
  std::vector<int> ids;
  for (const auto& [id, px] : a.px_by_id) {
    if (!b.px_by_id.count(id)) ids.push_back(id);
  }
  return ids;
}

// The least-squares homography board plane -> image through the corners of `ids`
// (cv::findHomography, method 0: all points, refined on the reprojection error); empty for
// fewer than kMinHomographyCorners.
cv::Mat image_from_board_of(const CharucoCorners& corners, const std::vector<int>& ids,
                            const std::vector<Eigen::Vector3d>& corners_in_board) {
  if (static_cast<int>(ids.size()) < kMinHomographyCorners) return {};
  std::vector<cv::Point2d> board_m, image_px;
  for (int id : ids) {
    board_m.emplace_back(corners_in_board[id].x(), corners_in_board[id].y());
    const Eigen::Vector2d& px = corners.px_by_id.at(id);
    image_px.emplace_back(px.x(), px.y());
  }
  return cv::findHomography(board_m, image_px, 0);
}

// RMS distance from the corners of `ids` to that homography, NaN without one. A flat print
// through a pinhole camera fits exactly, so what remains is localisation noise plus the lens's
// distortion and the paper's curl, which no corner finder removes.
double homography_rms_px(const CharucoCorners& corners, const std::vector<int>& ids,
                         const std::vector<Eigen::Vector3d>& corners_in_board) {
  const cv::Mat image_from_board = image_from_board_of(corners, ids, corners_in_board);
  if (image_from_board.empty()) return NAN;
  double sum_sq = 0;
  for (int id : ids) {
    std::vector<cv::Point2d> predicted_px;
    cv::perspectiveTransform(
        std::vector<cv::Point2d>{{corners_in_board[id].x(), corners_in_board[id].y()}},
        predicted_px, image_from_board);
    const Eigen::Vector2d& px = corners.px_by_id.at(id);
    const cv::Point2d d = predicted_px[0] - cv::Point2d(px.x(), px.y());
    sum_sq += d.dot(d);
  }
  return std::sqrt(sum_sq / static_cast<double>(ids.size()));
}

// The board's geometry as the photo shows it: waymark's markers taken back to the board plane
// through the homography of OpenCV's corners (which depend on the squares only), so their side
// measures the printed marker against the square and their centres the ids' layout (a layout
// off by a square puts them 40 mm away).
struct BoardCheck {
  int markers = 0;
  double marker_side_m = NAN;            // mean over the markers' four sides
  double largest_centre_offset_m = NAN;  // from the centre the layout gives each id
};

BoardCheck check_board(const cv::Mat& gray, const CharucoBoardSpec& board,
                       const CharucoCorners& opencv,
                       const std::vector<Eigen::Vector3d>& corners_in_board) {
  BoardCheck check;
  const cv::Mat image_from_board = image_from_board_of(opencv, ids_of(opencv), corners_in_board);
  if (image_from_board.empty()) return check;
  const cv::Mat board_from_image = image_from_board.inv();
  double side_sum_m = 0;
  check.largest_centre_offset_m = 0;
  for (const BoardMarker& marker : BoardDetector(board).detect(view_of(gray)).markers) {
    std::vector<cv::Point2d> image_px, board_m;
    for (const Eigen::Vector2d& px : marker.detection.corners_px)
      image_px.emplace_back(px.x(), px.y());
    cv::perspectiveTransform(image_px, board_m, board_from_image);
    cv::Point2d centre_m(0, 0), layout_centre_m(0, 0);
    for (int k = 0; k < 4; ++k) {
      side_sum_m += cv::norm(board_m[(k + 1) % 4] - board_m[k]);
      centre_m += board_m[k] / 4;
      layout_centre_m +=
          cv::Point2d(marker.corners_in_board[k].x(), marker.corners_in_board[k].y()) / 4;
    }
    check.largest_centre_offset_m =
        std::max(check.largest_centre_offset_m, cv::norm(centre_m - layout_centre_m));
    ++check.markers;
  }
  if (check.markers == 0) return BoardCheck{};
  check.marker_side_m = side_sum_m / (4.0 * check.markers);
  return check;
}

// cv::cornerSubPix started from the corners (the same ids), run as the peer runs it: waymark's
// distance to it is the project's criterion for real photos (mean at most 0.1 px, as for the
// checkerboard photos, boards/checkerboard_detector_photos_test.cc).
CharucoCorners corner_subpix_from(const cv::Mat& gray, const CharucoCorners& corners) {
  std::vector<cv::Point2f> refined;
  for (const auto& [id, px] : corners.px_by_id) {
    refined.emplace_back(static_cast<float>(px.x()), static_cast<float>(px.y()));
  }
  CharucoCorners out;
  if (refined.empty()) return out;
  opencv_corner_subpix(gray, refined);
  std::size_t k = 0;
  for (const auto& [id, px] : corners.px_by_id) {
    out.px_by_id[id] = Eigen::Vector2d(refined[k].x, refined[k].y);
    ++k;
  }
  return out;
}

std::string id_list(const std::vector<int>& ids) {
  if (ids.empty()) return "-";
  std::string text = std::to_string(ids.front());
  for (std::size_t k = 1; k < ids.size(); ++k) {
    text += ' ';
    text += std::to_string(ids[k]);
  }
  return text;
}

}  // namespace

nlohmann::json run_photos(int repeats, std::ostream& out) {
  const CharucoBoardSpec board = tutorial_board();
  const std::vector<Eigen::Vector3d> corners_in_board = charuco_corners_in_board(board);
  const std::unique_ptr<CharucoMethod> waymark = waymark_charuco_method(board);
  const std::unique_ptr<CharucoMethod> opencv =
      opencv_charuco_method(board, OpenCvCorners::kCornerSubPix);

  out << "## ChArUco corners on OpenCV's tutorial photos\n\n"
         "OpenCV's ChArUco tutorial photos (opencv-doc, 640x480 JPEG) of its printed board, "
         "charuco:5x7:40mm:20mm:aruco_6x6_250 (24 inner corners). No truth: waymark against "
         "opencv interpolate + cornerSubPix on the corners both find (distance, median and p95), "
         "waymark against cv::cornerSubPix started from its own corners (mean and largest; the "
         "real-photo criterion is a mean of at most 0.1 px), and the RMS residual of a "
         "homography fitted to the corners of the ids both find, when there are 8 or more: "
         "waymark's, OpenCV's, cornerSubPix's started from waymark's, and waymark's on all its "
         "corners (the residual includes the lens's distortion and the paper's curl). Photos "
         "with drawings over the board measure the drawings as much as the print. Time: median "
         "per photo, single-threaded.\n\n"
         "| photo | drawn over | waymark corners | opencv corners | only waymark | only opencv | "
         "waymark to opencv median px | p95 px | waymark to its cornerSubPix mean px | max px | "
         "homography RMS waymark px | opencv px | cornerSubPix from waymark's px | waymark, all "
         "its corners px | waymark ms | time / opencv's |\n"
         "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  nlohmann::json rows = nlohmann::json::array();
  std::ostringstream checks;
  for (const MarkerPhoto& photo : charuco_board_photos()) {
    const CharucoCorners ours = waymark->detect(photo.gray, repeats);
    const CharucoCorners theirs = opencv->detect(photo.gray, repeats);
    std::vector<int> common;
    std::vector<double> to_opencv_px;
    for (const auto& [id, px] : ours.px_by_id) {
      const auto it = theirs.px_by_id.find(id);
      if (it == theirs.px_by_id.end()) continue;
      common.push_back(id);
      to_opencv_px.push_back((px - it->second).norm());
    }
    const CharucoCorners ours_subpix = corner_subpix_from(photo.gray, ours);
    std::vector<double> to_subpix_px;
    for (const auto& [id, px] : ours.px_by_id) {
      to_subpix_px.push_back((px - ours_subpix.px_by_id.at(id)).norm());
    }
    double max_to_subpix_px = to_subpix_px.empty() ? NAN : 0.0;
    for (double d : to_subpix_px) max_to_subpix_px = std::max(max_to_subpix_px, d);
    const double ours_rms = homography_rms_px(ours, common, corners_in_board);
    const double theirs_rms = homography_rms_px(theirs, common, corners_in_board);
    const double ours_subpix_rms = homography_rms_px(ours_subpix, common, corners_in_board);
    const double ours_all_rms = homography_rms_px(ours, ids_of(ours), corners_in_board);
    const double median_px = median(to_opencv_px);
    const double p95_px = quantile(to_opencv_px, 0.95);
    const double mean_to_subpix_px = mean(to_subpix_px);
    const double time_ratio = ours.ms / theirs.ms;
    const BoardCheck board_check = check_board(photo.gray, board, theirs, corners_in_board);
    if (board_check.markers > 0) {
      checks << "- " << photo.name << ": " << board_check.markers << " markers, side "
             << fixed(1000 * board_check.marker_side_m, 2) << " mm ("
             << fixed(1000 * board.marker_m, 2) << " mm in the tutorial's board), centres at most "
             << fixed(1000 * board_check.largest_centre_offset_m, 2) << " mm from the layout's\n";
    }
    out << "| " << photo.name << " | " << (photo.drawn_over.empty() ? "nothing" : photo.drawn_over)
        << " | " << ours.px_by_id.size() << " | " << theirs.px_by_id.size() << " | "
        << id_list(ids_only_in(ours, theirs)) << " | " << id_list(ids_only_in(theirs, ours))
        << " | " << fixed(median_px, 3) << " | " << fixed(p95_px, 3) << " | "
        << fixed(mean_to_subpix_px, 3) << " | " << fixed(max_to_subpix_px, 3) << " | "
        << fixed(ours_rms, 3) << " | " << fixed(theirs_rms, 3) << " | " << fixed(ours_subpix_rms, 3)
        << " | " << fixed(ours_all_rms, 3) << " | " << fixed(ours.ms, 2) << " | "
        << fixed(time_ratio, 2) << " |\n";
    rows.push_back(
        {{"photo", photo.name},
         {"drawn_over", photo.drawn_over},
         {"waymark_ids", ids_of(ours)},
         {"opencv_ids", ids_of(theirs)},
         {"only_waymark_ids", ids_only_in(ours, theirs)},
         {"only_opencv_ids", ids_only_in(theirs, ours)},
         {"common_corners", common.size()},
         {"waymark_to_opencv_median_px", median_px},
         {"waymark_to_opencv_p95_px", p95_px},
         {"waymark_to_corner_subpix_mean_px", mean_to_subpix_px},
         {"waymark_to_corner_subpix_max_px", max_to_subpix_px},
         {"homography_rms_waymark_px", ours_rms},
         {"homography_rms_opencv_px", theirs_rms},
         {"homography_rms_corner_subpix_from_waymark_px", ours_subpix_rms},
         {"homography_rms_waymark_all_corners_px", ours_all_rms},
         {"waymark_ms", ours.ms},
         {"opencv_ms", theirs.ms},
         {"time_ratio_to_opencv", time_ratio},
         {"board_check_markers", board_check.markers},
         {"board_check_marker_side_m", board_check.marker_side_m},
         {"board_check_marker_side_to_board", board_check.marker_side_m / board.marker_m},
         {"board_check_largest_centre_offset_m", board_check.largest_centre_offset_m}});
  }
  out << "\nThe board as the photos show it: waymark's markers taken to the board plane through "
         "the homography of OpenCV's corners (photos where OpenCV finds 8 or more):\n\n"
      << checks.str() << "\n";
  return rows;
}

}  // namespace waymark::bench
