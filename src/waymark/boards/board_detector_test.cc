// ChArUco and grid boards on the shared synthetic generator (sim/charuco_views.h), cut so that
// only part of the board is in view: the corners found against the truth.

#include <waymark/boards/board_detector.h>

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include <waymark/boards/partial_charuco_view_test.h>
#include <waymark/core/error.h>
#include <waymark/core/image_view.h>
#include <waymark/markers/test_rng_test.h>

namespace waymark {
namespace {

struct CornerScore {
  int visible = 0;  // true corners inside the cut image
  int found = 0;
  int wrong = 0;  // reported outside the image or more than 1 px from the truth
  double sum_squared_px = 0;
  double rmse_px() const { return found > 0 ? std::sqrt(sum_squared_px / found) : 0; }
};

void score(const testing::PartialCharucoView& view, const BoardDetection& detection,
           CornerScore& total) {
  for (const auto& truth : view.corners_px) total.visible += truth.has_value() ? 1 : 0;
  for (const BoardPoint& point : detection.points) {
    const auto& truth = view.corners_px[point.id];
    const double error_px = truth ? (point.px - *truth).norm() : 1e9;
    if (error_px > 1) {
      ++total.wrong;
      continue;
    }
    ++total.found;
    total.sum_squared_px += error_px * error_px;
  }
}

// Views cut to their left or right 60 %, top or bottom 60 %: every board partly out of view.
CornerScore run(double marker_fraction, double min_side_px, int views) {
  CharucoViewSpec spec;
  spec.conditions = CharucoViewSpec::Conditions::kClean;
  spec.min_side_px = min_side_px;
  spec.max_side_px = 1.6 * min_side_px;
  CharucoBoardSpec board = spec.board;
  board.marker_m = board.square_m * marker_fraction;
  const BoardDetector detector(board);
  std::mt19937_64 rng = testing::test_rng();
  CornerScore total;
  for (int v = 0; v < views; ++v) {
    const int w = spec.width_px * 3 / 5;
    const int h = spec.height_px * 3 / 5;
    const cv::Rect keep(v % 2 == 0 ? 0 : spec.width_px - w, 0, w, spec.height_px);
    const cv::Rect keep_rows(0, v % 4 < 2 ? 0 : spec.height_px - h, spec.width_px, h);
    const testing::PartialCharucoView view =
        testing::partial_charuco_view(spec, marker_fraction, rng(), v % 3 == 2 ? keep_rows : keep);
    score(view, detector.detect(view_of(view.gray)), total);
  }
  return total;
}

TEST(BoardDetector, ChArUcoCornersOfPartialBoardsAreSubPixel) {
  // OpenCV's tutorial board (markers half the square) and a calibration board (0.75). Measured:
  // 436 of 445 visible corners at RMSE 0.018 px, 408 of 416 at 0.036 px; the misses are corners
  // at the cut, whose X-junction ring leaves the image.
  for (const double fraction : {0.5, 0.75}) {
    const CornerScore score = run(fraction, 20, 24);
    SCOPED_TRACE("marker fraction " + std::to_string(fraction));
    EXPECT_EQ(score.wrong, 0);
    EXPECT_GE(score.found, 0.9 * score.visible) << score.found << " of " << score.visible;
    EXPECT_LT(score.rmse_px(), 0.15);
  }
}

TEST(BoardDetector, ChArUcoCornersNeedAnAdjacentMarker) {
  CharucoViewSpec spec;
  spec.conditions = CharucoViewSpec::Conditions::kClean;
  const testing::PartialCharucoView view = testing::partial_charuco_view(
      spec, 0.75, testing::test_rng()(), cv::Rect(0, 0, spec.width_px, spec.height_px));
  const BoardDetector detector(view.board);
  const GrayImageView image = view_of(view.gray);
  BoardDetection all = detector.detect(image);
  ASSERT_GT(all.markers.size(), 4u);
  // Without the markers, no corner; with one marker, only its up to four corners.
  std::vector<MarkerDetection> markers;
  EXPECT_TRUE(detector.detect(image, markers).points.empty());
  markers.push_back(all.markers[0].detection);
  const BoardDetection one = detector.detect(image, markers);
  EXPECT_LE(one.points.size(), 4u);
  EXPECT_GE(one.points.size(), 1u);
  for (const BoardPoint& p : one.points) EXPECT_EQ(p.marker_ids[0], all.markers[0].detection.id);
  // An id seen twice is dropped.
  markers.push_back(all.markers[0].detection);
  EXPECT_TRUE(detector.detect(image, markers).markers.empty());
}

TEST(BoardDetector, GridPointsAreTheMarkersCorners) {
  CharucoViewSpec spec;
  spec.conditions = CharucoViewSpec::Conditions::kClean;
  const testing::PartialCharucoView view = testing::partial_charuco_view(
      spec, 0.75, testing::test_rng()(), cv::Rect(0, 0, spec.width_px, spec.height_px));
  // The ChArUco board's markers read as a grid board of the same family: ids and corners.
  const BoardDetector detector(GridBoardSpec{4, 4, 0.03, 0.01, view.board.family});
  const BoardDetection detection = detector.detect(view_of(view.gray));
  ASSERT_EQ(detection.markers.size(), 16u);  // ids 0..15 of the 17
  ASSERT_EQ(detection.points.size(), 64u);
  for (std::size_t i = 0; i < detection.points.size(); ++i) {
    const BoardPoint& p = detection.points[i];
    EXPECT_EQ(p.id, static_cast<int>(i));
    EXPECT_EQ(p.px, detection.markers[i / 4].detection.corners_px[i % 4]);
    EXPECT_EQ(p.in_board, detection.markers[i / 4].corners_in_board[i % 4]);
  }
}

TEST(BoardDetector, BadOptionsAreRejected) {
  BoardDetectorOptions options;
  options.max_corner_shift_fraction = 0;
  EXPECT_THROW(BoardDetector(CharucoBoardSpec{}, options), InvalidArgument);
  EXPECT_THROW(BoardDetector(CharucoBoardSpec{1, 5, 0.04, 0.02, "aruco_6x6_250"}), InvalidArgument);
}

}  // namespace
}  // namespace waymark
