// OpenCV compatibility: a ChArUco board drawn by OpenCV 4.6 (CharucoBoard::create(...)->draw)
// is detected with the corner ids that OpenCV's own interpolateCornersCharuco gives, whole,
// warped in perspective and cut; on cut boards we find a few more (OpenCV leaves out the corners
// next to the cut), all where they truly are.

#include <waymark/boards/board_detector.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/aruco.hpp>
#include <opencv2/aruco/charuco.hpp>
#include <opencv2/imgproc.hpp>

#include <waymark/core/image_view.h>

namespace waymark {
namespace {

struct Case {
  int squares_x;
  int squares_y;
  double marker_fraction;
  cv::aruco::PREDEFINED_DICTIONARY_NAME dictionary;
  std::string family;
};

cv::Mat flat_board(const cv::Ptr<cv::aruco::CharucoBoard>& board) {
  cv::Mat flat;
  board->draw(
      cv::Size(100 * board->getChessboardSize().width, 100 * board->getChessboardSize().height),
      flat, 40, 1);
  return flat;
}

std::map<int, cv::Point2f> opencv_corners(const cv::Mat& image,
                                          const cv::Ptr<cv::aruco::CharucoBoard>& board) {
  std::vector<std::vector<cv::Point2f>> marker_corners;
  std::vector<int> marker_ids;
  cv::aruco::detectMarkers(image, board->dictionary, marker_corners, marker_ids);
  std::vector<cv::Point2f> corners;
  std::vector<int> ids;
  if (!marker_ids.empty()) {
    cv::aruco::interpolateCornersCharuco(marker_corners, marker_ids, image, board, corners, ids);
  }
  std::map<int, cv::Point2f> by_id;
  for (std::size_t i = 0; i < ids.size(); ++i) by_id[ids[i]] = corners[i];
  return by_id;
}

// The true corners of the drawn board seen through `warp`. draw() puts every square edge on a
// pixel boundary, half a pixel before the first pixel of the square in pixel-centre coordinates
// (OpenCV's and waymark's); OpenCV's corners on the flat drawing land on that first pixel's centre
// (224.0 for an edge at 223.5), so they give the boundaries once rounded.
std::map<int, cv::Point2d> true_corners(const cv::Ptr<cv::aruco::CharucoBoard>& board,
                                        const cv::Mat& warp) {
  const std::map<int, cv::Point2f> flat = opencv_corners(flat_board(board), board);
  EXPECT_EQ(flat.size(), board->chessboardCorners.size());
  std::vector<cv::Point2d> edges;
  for (const auto& [id, px] : flat) {
    edges.emplace_back(std::round(px.x) - 0.5, std::round(px.y) - 0.5);
  }
  std::vector<cv::Point2d> seen;
  cv::perspectiveTransform(edges, seen, warp);
  std::map<int, cv::Point2d> truth;
  std::size_t i = 0;
  for (const auto& [id, px] : flat) truth[id] = seen[i++];
  return truth;
}

// Ours: every corner OpenCV finds, with its id, and any other we find, each within 0.1 px of the
// truth (OpenCV's are half a pixel off on these hard-edged drawings, see true_corners).
void expect_same_corners(const Case& c, const cv::Mat& warp, const cv::Rect& keep) {
  const auto board = cv::aruco::CharucoBoard::create(
      c.squares_x, c.squares_y, 0.04f, static_cast<float>(0.04 * c.marker_fraction),
      cv::aruco::getPredefinedDictionary(c.dictionary));
  const cv::Mat flat = flat_board(board);
  cv::Mat seen;
  cv::warpPerspective(flat, seen, warp, cv::Size(flat.cols + 200, flat.rows + 200),
                      cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(255));
  const cv::Mat image = seen(keep).clone();
  const std::map<int, cv::Point2f> theirs = opencv_corners(image, board);
  ASSERT_GT(theirs.size(), 4u);
  const std::map<int, cv::Point2d> truth = true_corners(board, warp);

  const BoardDetector detector(
      CharucoBoardSpec{c.squares_x, c.squares_y, 0.04, 0.04 * c.marker_fraction, c.family});
  std::map<int, Eigen::Vector2d> ours;
  for (const BoardPoint& p : detector.detect(view_of(image)).points) ours[p.id] = p.px;
  for (const auto& [id, px] : theirs) EXPECT_EQ(ours.count(id), 1u) << "OpenCV's corner " << id;
  for (const auto& [id, px] : ours) {
    const cv::Point2d expected = truth.at(id) - cv::Point2d(keep.x, keep.y);
    EXPECT_LT((px - Eigen::Vector2d(expected.x, expected.y)).norm(), 0.1) << "corner " << id;
  }
}

const Case kCases[] = {
    {5, 7, 0.5, cv::aruco::DICT_6X6_250, "aruco_6x6_250"},  // OpenCV's tutorial board
    {6, 8, 0.75, cv::aruco::DICT_4X4_50, "aruco_4x4_50"},   // even rows: still black top-left
    {8, 5, 0.7, cv::aruco::DICT_5X5_100, "aruco_5x5_100"},
};

cv::Mat perspective(const cv::Size& size) {
  const std::vector<cv::Point2f> from = {
      {0, 0},
      {static_cast<float>(size.width), 0},
      {static_cast<float>(size.width), static_cast<float>(size.height)},
      {0, static_cast<float>(size.height)}};
  const float w = static_cast<float>(size.width), h = static_cast<float>(size.height);
  const std::vector<cv::Point2f> to = {{120, 60}, {w + 40, 130}, {w - 10, h + 150}, {70, h + 40}};
  return cv::getPerspectiveTransform(from, to);
}

cv::Size drawn_size(const Case& c) { return {100 * c.squares_x, 100 * c.squares_y}; }

TEST(BoardDetectorPeer, FlatOpenCvBoardGivesOpenCvsCornerIds) {
  for (const Case& c : kCases) {
    SCOPED_TRACE(c.family);
    const cv::Mat shift = (cv::Mat_<double>(3, 3) << 1, 0, 100, 0, 1, 100, 0, 0, 1);
    const cv::Size size = drawn_size(c);
    expect_same_corners(c, shift, cv::Rect(0, 0, size.width + 200, size.height + 200));
  }
}

TEST(BoardDetectorPeer, WarpedAndCutOpenCvBoardGivesOpenCvsCornerIds) {
  for (const Case& c : kCases) {
    SCOPED_TRACE(c.family);
    const cv::Size size = drawn_size(c);
    const cv::Mat warp = perspective(size);
    expect_same_corners(c, warp, cv::Rect(0, 0, size.width + 200, size.height + 200));
    // The left 55 % and the bottom 60 %: a partly visible board.
    expect_same_corners(c, warp, cv::Rect(0, 0, (size.width + 200) * 55 / 100, size.height + 200));
    expect_same_corners(
        c, warp,
        cv::Rect(0, (size.height + 200) * 2 / 5, size.width + 200, (size.height + 200) * 3 / 5));
  }
}

}  // namespace
}  // namespace waymark
