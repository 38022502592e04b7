// End to end on rendered ChArUco views, the board partly out of view in many of them: the
// renderer draws it through a distorted lens, BoardDetector finds the visible corners, the
// calibration recovers the lens.

#include <waymark/calib/calibrate_images.h>

#include <iostream>

#include <gtest/gtest.h>

#include <waymark/boards/board_detector.h>
#include <waymark/calib/check_calibration.h>
#include <waymark/calib/mat_frame_source_test.h>
#include <waymark/calib/synthetic_views_test.h>
#include <waymark/core/image_view.h>
#include <waymark/markers/test_rng_test.h>
#include <waymark/sim/charuco_calibration_views.h>

namespace waymark {
namespace {

constexpr int kViews = 20;

// charuco:9x6:30mm:22.5mm:aruco_6x6_250: 40 inner corners; the marker prints on whole pixels.
CharucoBoardSpec board_spec() {
  CharucoBoardSpec board;
  board.squares_x = 9;
  board.squares_y = 6;
  board.square_m = 0.03;
  board.marker_m = 0.0225;
  return board;
}

// test::truth_camera()'s lens at half its resolution (640x360), for the rendering's cost.
CharucoCalibrationViewSpec view_spec() {
  CharucoCalibrationViewSpec spec;
  spec.camera = test::truth_camera().scaled(0.5);
  spec.board = board_spec();
  return spec;
}

struct RenderedSet {
  std::vector<cv::Mat> images;
  int partial = 0;
};

RenderedSet render_views(std::mt19937_64& rng) {
  RenderedSet set;
  for (int k = 0; k < kViews; ++k) {
    const CharucoCalibrationView view = random_charuco_calibration_view(view_spec(), rng());
    set.images.push_back(view.rendered.gray);
    set.partial += view.partial ? 1 : 0;
  }
  return set;
}

// Bounds: 0.25 px on fx, fy, cx and cy (0.05 % of the 500 px focal length). The fit reports
// 1-sigma deviations of 0.03..0.06 px on these views (corners 0.03 px RMS from their fit), so
// the bound leaves 4 sigma and more for chance, while a corner misplaced by its id, a board
// geometry off by a print pixel or a view's corners paired with the wrong board points moves
// the fit by pixels.
TEST(CalibrateCharuco, RecoversTheLensFromPartlyVisibleBoards) {
  std::mt19937_64 rng = testing::test_rng();
  const RenderedSet set = render_views(rng);
  ASSERT_GE(set.partial, kViews / 3) << "the views should have many partial boards";
  const Camera truth = view_spec().camera;
  test::MatFrameSource source(set.images);
  const ImageCalibration result = calibrate_images(source, board_spec(), {}, {});
  EXPECT_GE(result.detected.views.size(), static_cast<std::size_t>(kViews - 1));
  int partial_views = 0;
  for (const CalibrationView& view : result.detected.views) {
    ASSERT_GE(view.corners_px.size(), static_cast<std::size_t>(kMinCalibrationViewPoints));
    partial_views += view.corners_px.size() < 40 ? 1 : 0;
  }
  EXPECT_GE(partial_views, kViews / 3);
  const Camera& c = result.calibration.fit.camera;
  constexpr double kBoundPx = 0.25;
  EXPECT_NEAR(c.fx_px(), truth.fx_px(), kBoundPx);
  EXPECT_NEAR(c.fy_px(), truth.fy_px(), kBoundPx);
  EXPECT_NEAR(c.cx_px(), truth.cx_px(), kBoundPx);
  EXPECT_NEAR(c.cy_px(), truth.cy_px(), kBoundPx);
  EXPECT_NEAR(c.distortion().k1, truth.distortion().k1, 0.01);
  EXPECT_LT(result.calibration.fit.rms_px, 0.1);
  EXPECT_TRUE(result.calibration.rejected.empty());
  EXPECT_FALSE(result.advice.empty());
  const IntrinsicsStdDev& s = result.calibration.fit.std_dev;
  std::cout << "charuco: fx " << c.fx_px() - truth.fx_px() << " (sd " << s.fx_px << ") fy "
            << c.fy_px() - truth.fy_px() << " (sd " << s.fy_px << ") cx "
            << c.cx_px() - truth.cx_px() << " (sd " << s.cx_px << ") cy "
            << c.cy_px() - truth.cy_px() << " (sd " << s.cy_px << ") rms "
            << result.calibration.fit.rms_px << " px, " << partial_views << " partial views\n";

  // The same views check the calibration: their error is the fit's.
  test::MatFrameSource again(set.images);
  const CalibrationCheck check = check_calibration_images(again, c, board_spec(), {}, {});
  EXPECT_EQ(check.views.size(), result.detected.views.size());
  EXPECT_LT(check.rms_px, 1.5 * result.calibration.fit.rms_px);
}

// A view of a single row of corners, or of five corners, cannot be a calibration view.
TEST(CalibrationView, NeedsSixPointsNotOnALine) {
  std::vector<Eigen::Vector3d> row;
  for (int k = 0; k < 8; ++k) row.emplace_back(0.03 * k, 0.01, 0);
  EXPECT_FALSE(has_enough_calibration_points(row));
  std::vector<Eigen::Vector3d> two_rows = row;
  two_rows[7].y() += 0.03;
  EXPECT_TRUE(has_enough_calibration_points(two_rows));
  two_rows.resize(5);
  two_rows.back().y() += 0.03;
  EXPECT_FALSE(has_enough_calibration_points(two_rows));
}

// A frame in which the board shows too few corners counts as a frame without a board, and
// the frames with enough are views.
TEST(CalibrateCharuco, AFrameWithTooFewCornersIsNoBoard) {
  std::mt19937_64 rng = testing::test_rng();
  CharucoCalibrationViewSpec spec = view_spec();
  spec.partial_chance = 0;
  const CharucoCalibrationView view = random_charuco_calibration_view(spec, rng());
  // Only the part of the image around inner corners 0, 1, 8 and 9 (a 2x2 block at the top-left)
  // is left, grey elsewhere: the markers there give those corners and no others.
  cv::Rect2d around_corners;
  for (const int id : {0, 1, 8, 9}) {
    const Eigen::Vector2d& p = *view.corners_px.at(id);
    around_corners |= cv::Rect2d(p.x(), p.y(), 1, 1);
  }
  const double grow = 0.6 * (*view.corners_px[1] - *view.corners_px[0]).norm();
  const cv::Rect keep =
      cv::Rect(cv::Rect2d(around_corners.x - grow, around_corners.y - grow,
                          around_corners.width + 2 * grow, around_corners.height + 2 * grow)) &
      cv::Rect(0, 0, view.rendered.gray.cols, view.rendered.gray.rows);
  cv::Mat few_corners(view.rendered.gray.size(), CV_8UC1, cv::Scalar(128));
  view.rendered.gray(keep).copyTo(few_corners(keep));
  const std::size_t corners_found =
      BoardDetector(board_spec()).detect(view_of(few_corners)).points.size();
  ASSERT_GE(corners_found, 1u) << "the frame should show some corners, too few to use";
  ASSERT_LT(corners_found, static_cast<std::size_t>(kMinCalibrationViewPoints));
  test::MatFrameSource source({few_corners, view.rendered.gray});
  const DetectedViews detected = detect_views(source, board_spec(), {}, {});
  ASSERT_EQ(detected.frames_without_board.size(), 1u);
  EXPECT_EQ(detected.frames_without_board[0], "frame0.png");
  ASSERT_EQ(detected.views.size(), 1u);
  EXPECT_EQ(detected.views[0].source, "frame1.png");
  EXPECT_EQ(detected.views[0].corners_px.size(), detected.views[0].corners_in_board_m.size());
}

}  // namespace
}  // namespace waymark
