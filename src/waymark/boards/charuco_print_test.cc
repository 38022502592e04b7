#include <waymark/boards/charuco_print.h>

#include <cmath>
#include <map>

#include <gtest/gtest.h>
#include <opencv2/aruco.hpp>
#include <opencv2/aruco/charuco.hpp>

#include <waymark/core/error.h>

namespace waymark {
namespace {

// Print pixel coordinates (pixel (0,0)'s centre at (0,0)) of a point of the board frame.
cv::Point2d print_pixel(const TargetPrint& print, const Eigen::Vector3d& p) {
  return {(p.x() - print.top_left_in_target_m.x()) / print.metres_per_pixel - 0.5,
          (print.top_left_in_target_m.y() - p.y()) / print.metres_per_pixel - 0.5};
}

// OpenCV 4.6's own board of the same spec: its object points (origin at the board's top-left
// corner, x right, y down as drawn) are every marker's corners in id order.
void expect_opencv_layout(const CharucoBoardSpec& spec) {
  const TargetPrint print = print_charuco_board(spec);
  const auto board = cv::aruco::CharucoBoard::create(
      spec.squares_x, spec.squares_y, static_cast<float>(spec.square_m),
      static_cast<float>(spec.marker_m),
      cv::aruco::getPredefinedDictionary(cv::aruco::DICT_6X6_250));
  ASSERT_EQ(static_cast<int>(board->ids.size()), spec.marker_count());
  ASSERT_EQ(print.keypoints_in_target.size(), 4 * board->ids.size());
  // Ours is centred: the squares' top-left corner is at (-W/2, H/2) of the squares' extent.
  const double half_w = 0.5 * spec.squares_x * spec.square_m;
  const double half_h = 0.5 * spec.squares_y * spec.square_m;
  for (std::size_t i = 0; i < board->ids.size(); ++i) {
    EXPECT_EQ(board->ids[i], static_cast<int>(i));
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d& ours = print.keypoints_in_target[4 * i + k];
      const cv::Point3f& theirs = board->objPoints[i][k];
      // Within the one print pixel by which a printed square may depart from the spec.
      const double tolerance = spec.squares_x * print.metres_per_pixel;
      EXPECT_NEAR(ours.x() + half_w, theirs.x, tolerance) << "marker " << i << " corner " << k;
      EXPECT_NEAR(half_h - ours.y(), theirs.y, tolerance) << "marker " << i << " corner " << k;
    }
  }
}

TEST(CharucoPrint, LayoutIsOpenCvs) {
  expect_opencv_layout({});  // the tutorial's 5x7 board, markers half the square
  CharucoBoardSpec wide;
  wide.squares_x = 6;
  wide.squares_y = 8;  // an even row count: OpenCV 4.6 still starts with a black square
  wide.square_m = 0.03;
  wide.marker_m = 0.0225;
  expect_opencv_layout(wide);
}

// OpenCV reads every marker of the print, with our id, at our keypoints: the cells are drawn
// as the dictionary has them and the keypoints are where the markers are.
TEST(CharucoPrint, OpenCvReadsEveryMarkerAtItsKeypoints) {
  CharucoBoardSpec spec;
  spec.marker_m = 0.03;
  const TargetPrint print = print_charuco_board(spec, 5, 1.0);
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  cv::aruco::detectMarkers(print.gray, cv::aruco::getPredefinedDictionary(cv::aruco::DICT_6X6_250),
                           corners, ids);
  ASSERT_EQ(static_cast<int>(ids.size()), spec.marker_count());
  std::map<int, std::vector<cv::Point2f>> found;
  for (std::size_t i = 0; i < ids.size(); ++i) found[ids[i]] = corners[i];
  for (int id = 0; id < spec.marker_count(); ++id) {
    ASSERT_EQ(found.count(id), 1u) << id;
    for (int k = 0; k < 4; ++k) {
      const cv::Point2d expected = print_pixel(print, print.keypoints_in_target[4 * id + k]);
      // OpenCV's unrefined corners lie on the outermost ink pixels' centres: half a pixel in.
      EXPECT_LT(cv::norm(cv::Point2d(found[id][k]) - expected), 0.75) << id << " " << k;
    }
  }
  // The top-left square is black, the square right of it white around its marker.
  const cv::Point2d first = print_pixel(print, print.keypoints_in_target[0]);
  const int square_px = static_cast<int>(std::lround(spec.square_m / print.metres_per_pixel));
  EXPECT_EQ(print.gray.at<std::uint8_t>(static_cast<int>(first.y) + 2,
                                        static_cast<int>(first.x) - square_px / 2),
            0);
  EXPECT_EQ(print.gray.at<std::uint8_t>(static_cast<int>(first.y) - 2, static_cast<int>(first.x)),
            255);
  EXPECT_EQ(
      print.gray.at<std::uint8_t>(static_cast<int>(first.y) + 2, static_cast<int>(first.x) + 2), 0);
}

TEST(CharucoPrint, BadSpecsAreRejected) {
  const auto rejects = [](auto change) {
    CharucoBoardSpec spec;
    change(spec);
    EXPECT_THROW(print_charuco_board(spec), InvalidArgument);
  };
  rejects([](CharucoBoardSpec& s) { s.squares_x = 1; });
  rejects([](CharucoBoardSpec& s) { s.marker_m = s.square_m; });
  rejects([](CharucoBoardSpec& s) { s.family = "aruco_9x9_1"; });
  rejects([](CharucoBoardSpec& s) {
    s.family = "aruco_4x4_50";
    s.squares_x = 10;
    s.squares_y = 11;  // 55 markers
  });
  rejects([](CharucoBoardSpec& s) { s.marker_m = s.square_m * 1e-4; });  // a 10 GP print
  EXPECT_THROW(print_charuco_board({}, 0), InvalidArgument);
  EXPECT_THROW(print_charuco_board({}, 4, -1), InvalidArgument);
}

}  // namespace
}  // namespace waymark
