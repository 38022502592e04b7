#include <waymark/boards/checkerboard_detector.h>

#include <thread>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <waymark/boards/rendered_board_test.h>
#include <waymark/core/error.h>

namespace waymark {
namespace {

using test::BoardView;
using test::render_board;
using test::RenderedBoard;
using test::rmse_px;

std::optional<CheckerboardDetection> detect(const cv::Mat& gray, CheckerboardGrid grid,
                                            CheckerboardDetectorOptions options = {}) {
  return CheckerboardDetector(grid, options).detect(view_of(gray));
}

// Adds seeded Gaussian noise of `sigma` grey levels.
cv::Mat with_noise(const cv::Mat& gray, double sigma, std::uint32_t seed) {
  cv::RNG rng(seed);
  cv::Mat noise(gray.size(), CV_32F);
  rng.fill(noise, cv::RNG::NORMAL, 0, sigma);
  cv::Mat noisy;
  gray.convertTo(noisy, CV_32F);
  noisy += noise;
  noisy.convertTo(noisy, CV_8U);
  return noisy;
}

TEST(CheckerboardDetector, FindsRotatedBoardsInPrintedOrder) {
  for (const double roll : {0.0, 90.0, 180.0, 270.0, 33.0}) {
    BoardView view;
    view.roll_deg = roll;
    const RenderedBoard board = render_board(view);
    const auto found = detect(board.gray, view.grid);
    ASSERT_TRUE(found) << "roll " << roll;
    ASSERT_EQ(found->corners_px.size(), 54u);
    EXPECT_FALSE(found->orientation_ambiguous);
    EXPECT_LT(rmse_px(found->corners_px, board.corners_px), 0.05) << "roll " << roll;
    ASSERT_EQ(found->corner_quality.size(), 54u);
    for (const double q : found->corner_quality) {
      EXPECT_GT(q, 0.3);
      EXPECT_LE(q, 1.0);
    }
  }
}

TEST(CheckerboardDetector, SubPixelAccuracyOverDistanceAndTilt) {
  struct Case {
    double distance_m, tilt_deg, tilt_axis_deg, roll_deg;
    int width, height;
  };
  for (const Case& c : {Case{0.3, 0, 90, 10, 640, 480}, Case{0.6, 45, 90, 0, 640, 480},
                        Case{0.8, 60, 30, 20, 1280, 720}, Case{1.5, 30, 0, 200, 1280, 720},
                        Case{0.45, 55, 120, 95, 640, 480}}) {
    BoardView view;
    view.distance_m = c.distance_m;
    view.tilt_deg = c.tilt_deg;
    view.tilt_axis_deg = c.tilt_axis_deg;
    view.roll_deg = c.roll_deg;
    view.width = c.width;
    view.height = c.height;
    view.focal_px = 0.9 * c.width;
    const RenderedBoard board = render_board(view);
    const auto found = detect(board.gray, view.grid);
    ASSERT_TRUE(found) << "distance " << c.distance_m << " tilt " << c.tilt_deg;
    EXPECT_LT(rmse_px(found->corners_px, board.corners_px), 0.05)
        << "distance " << c.distance_m << " tilt " << c.tilt_deg;
  }
}

TEST(CheckerboardDetector, AccuracyWithNoise) {
  for (const double distance : {0.4, 0.9}) {
    BoardView view;
    view.distance_m = distance;
    view.tilt_deg = 30;
    view.roll_deg = 15;
    const RenderedBoard board = render_board(view);
    const cv::Mat noisy = with_noise(board.gray, 5, 7);
    const auto found = detect(noisy, view.grid);
    ASSERT_TRUE(found) << "distance " << distance;
    EXPECT_LT(rmse_px(found->corners_px, board.corners_px), 0.15) << "distance " << distance;
  }
}

TEST(CheckerboardDetector, FindsSmallAndLargeSquares) {
  for (const double square_px : {8.0, 12.0, 160.0}) {
    BoardView view;
    view.grid = square_px > 100 ? CheckerboardGrid{4, 3} : CheckerboardGrid{9, 6};
    view.distance_m = view.focal_px * view.square_m / square_px;
    view.roll_deg = 7;
    const RenderedBoard board = render_board(view);
    const auto found = detect(board.gray, view.grid);
    ASSERT_TRUE(found) << square_px << " px squares";
    EXPECT_LT(rmse_px(found->corners_px, board.corners_px), 0.05) << square_px << " px squares";
  }
}

TEST(CheckerboardDetector, SymmetricBoardsAreFlaggedAndOrderedDeterministically) {
  // 9x7 and 8x6 squares look the same after a half turn.
  for (const CheckerboardGrid grid : {CheckerboardGrid{8, 6}, CheckerboardGrid{7, 5}}) {
    for (const double roll : {5.0, 185.0}) {
      BoardView view;
      view.grid = grid;
      view.roll_deg = roll;
      const RenderedBoard board = render_board(view);
      const auto found = detect(board.gray, grid);
      ASSERT_TRUE(found) << grid.describe();
      EXPECT_TRUE(found->orientation_ambiguous) << grid.describe();
      // Both views give the order whose rows run down the image: the printed order for the
      // upright board, the reversed one for the board turned upside down.
      std::vector<Eigen::Vector2d> expected = board.corners_px;
      if (roll > 90) std::reverse(expected.begin(), expected.end());
      EXPECT_LT(rmse_px(found->corners_px, expected), 0.05) << grid.describe() << " roll " << roll;
    }
  }
}

TEST(CheckerboardDetector, QuarterTurnOfTheImageKeepsThePrintedIndices) {
  BoardView view;
  view.tilt_deg = 25;
  view.roll_deg = 12;
  const RenderedBoard board = render_board(view);
  cv::Mat turned;
  cv::rotate(board.gray, turned, cv::ROTATE_90_CLOCKWISE);
  const auto upright = detect(board.gray, view.grid);
  const auto rotated = detect(turned, view.grid);
  ASSERT_TRUE(upright);
  ASSERT_TRUE(rotated);
  for (std::size_t k = 0; k < upright->corners_px.size(); ++k) {
    // Clockwise: pixel (x, y) moves to (height - 1 - y, x).
    const Eigen::Vector2d expected(board.gray.rows - 1 - upright->corners_px[k].y(),
                                   upright->corners_px[k].x());
    EXPECT_LT((rotated->corners_px[k] - expected).norm(), 0.02) << "corner " << k;
  }
}

TEST(CheckerboardDetector, RobustToLightingBlurAndCutMargin) {
  BoardView view;
  view.tilt_deg = 20;
  view.roll_deg = 8;
  const RenderedBoard board = render_board(view);
  cv::Mat image;
  board.gray.convertTo(image, CV_32F);

  // Low contrast (black 90, white 150) under a left-to-right gradient and a hot spot.
  cv::Mat lit = image * (60.0 / 255) + 90;
  for (int y = 0; y < lit.rows; ++y) {
    for (int x = 0; x < lit.cols; ++x) {
      const double gradient = 0.6 + 0.8 * x / lit.cols;
      const double dx = x - 400.0, dy = y - 200.0;
      const double spot = 90 * std::exp(-(dx * dx + dy * dy) / (2 * 40.0 * 40.0));
      lit.at<float>(y, x) = static_cast<float>(lit.at<float>(y, x) * gradient + spot);
    }
  }
  cv::Mat lit8;
  lit.convertTo(lit8, CV_8U);
  auto found = detect(lit8, view.grid);
  ASSERT_TRUE(found) << "gradient, hot spot, low contrast";
  EXPECT_LT(rmse_px(found->corners_px, board.corners_px), 0.1);

  cv::Mat blurred;
  cv::GaussianBlur(board.gray, blurred, cv::Size(), 2.0);
  found = detect(blurred, view.grid);
  ASSERT_TRUE(found) << "blur";
  EXPECT_LT(rmse_px(found->corners_px, board.corners_px), 0.1);

  // Board filling the frame: the outer squares run off the image, no white margin visible.
  BoardView close;
  close.margin_squares = 0;
  close.distance_m = 0.25;
  close.roll_deg = 3;
  const RenderedBoard cut = render_board(close);
  for (const Eigen::Vector2d& c : cut.corners_px) {
    ASSERT_TRUE(c.x() > 5 && c.y() > 5 && c.x() < cut.gray.cols - 6 && c.y() < cut.gray.rows - 6);
  }
  found = detect(cut.gray, close.grid);
  ASSERT_TRUE(found) << "cut margin";
  EXPECT_LT(rmse_px(found->corners_px, cut.corners_px), 0.05);
}

TEST(CheckerboardDetector, PartialOrWrongSizeBoardIsNoBoard) {
  BoardView view;
  const RenderedBoard board = render_board(view);
  // Right grid, but two columns of corners cut off by the image edge.
  const cv::Mat cropped = board.gray(cv::Rect(0, 0, 260, 480)).clone();
  EXPECT_FALSE(detect(cropped, view.grid));
  // A 9x6 board is neither an 8x6 nor a 9x5 nor a 10x6 one.
  EXPECT_FALSE(detect(board.gray, {8, 6}));
  EXPECT_FALSE(detect(board.gray, {9, 5}));
  EXPECT_FALSE(detect(board.gray, {10, 6}));
  EXPECT_TRUE(detect(board.gray, {9, 6}));
}

TEST(CheckerboardDetector, NoBoardInNoise) {
  cv::RNG rng(20261214);
  for (int k = 0; k < 4; ++k) {
    cv::Mat noise(480, 640, CV_8U);
    rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
    cv::Mat smooth;
    cv::GaussianBlur(noise, smooth, cv::Size(), 1.0 + k);
    cv::normalize(smooth, smooth, 0, 255, cv::NORM_MINMAX);
    EXPECT_FALSE(detect(noise, {9, 6})) << "white noise " << k;
    EXPECT_FALSE(detect(smooth, {9, 6})) << "smoothed noise " << k;
    EXPECT_FALSE(detect(smooth, {3, 3})) << "smoothed noise, small grid " << k;
  }
}

TEST(CheckerboardDetector, ReentrantAcrossThreads) {
  BoardView view;
  view.roll_deg = 40;
  const RenderedBoard board = render_board(view);
  const CheckerboardDetector detector(view.grid);
  std::vector<std::optional<CheckerboardDetection>> results(4);
  std::vector<std::thread> threads;
  for (auto& result : results) {
    threads.emplace_back([&] { result = detector.detect(view_of(board.gray)); });
  }
  for (auto& t : threads) t.join();
  for (const auto& result : results) {
    ASSERT_TRUE(result);
    EXPECT_LT(rmse_px(result->corners_px, board.corners_px), 0.05);
  }
}

TEST(CheckerboardDetector, RejectsInvalidInputWithMessages) {
  CheckerboardDetectorOptions bad;
  bad.grid_tolerance = 0.9;
  EXPECT_THROW(CheckerboardDetector({9, 6}, bad), InvalidArgument);
  bad = {};
  bad.max_refinement_half_window_px = 1;
  EXPECT_THROW(CheckerboardDetector({9, 6}, bad), InvalidArgument);
  EXPECT_THROW(CheckerboardDetector({1, 6}), InvalidArgument);
  try {
    CheckerboardDetector({9, 6}).detect(GrayImageView{});
    FAIL() << "an empty image must throw";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("9x6 inner corners (10x7 squares)"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace waymark
