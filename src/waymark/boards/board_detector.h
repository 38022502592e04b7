#pragma once
// Finds a board of markers (marker_board.h: ChArUco or grid) in an image, whole or in part, as
// points with ids: the 2-D observations of a joint pose or a calibration view.
//
// From the markers of the board's family (ids on the board; an id seen twice is dropped, as
// neither copy can be trusted):
//   * grid: every marker's four corners, point id 4 * marker id + corner (TL, TR, BR, BL);
//   * ChArUco: the inner chessboard corners, with OpenCV's ids (marker_board.h). Each corner
//     next to a found marker (the two white squares that touch it diagonally) is predicted by
//     the homography of that marker's corners (the mean of both when both are found), refined
//     to sub-pixel on the image as the checkerboard detector's corners are (Foerstner's edge
//     fit, internal/corner_refinement.h) in a window inside the white gap between the square's
//     corner and the markers, and kept only when the fit converges within
//     max_corner_shift_fraction of that gap from the prediction and the point is an
//     X-junction. A corner off the image, covered or half in shadow is so left out, and the
//     corners that are visible are reported.

#include <array>
#include <vector>

#include <Eigen/Core>

#include <waymark/boards/marker_board.h>
#include <waymark/core/image_view.h>
#include <waymark/detect/marker_detector.h>

namespace waymark {

struct BoardDetectorOptions {
  // The marker detector's options; its families are replaced by the board's family.
  MarkerDetectorOptions markers;
  // ChArUco: how far the refined corner may lie from its prediction, as a fraction of the
  // white gap between the square's corner and the nearest marker corner (the distance the
  // prediction's errors must stay well inside for the fit to find the right junction). Lower
  // is stricter against a corner drawn off by a nearby edge; 0..1, default 0.5.
  double max_corner_shift_fraction = 0.5;
  // ChArUco: least X-junction contrast (grey levels) of a kept corner; as
  // CheckerboardDetectorOptions::min_corner_contrast. Default 12.
  double min_corner_contrast = 12;

  // Throws InvalidArgument naming the first bad field.
  void validate() const;
};

struct BoardPoint {
  int id = 0;  // ChArUco: OpenCV's corner id; grid: 4 * marker id + corner
  Eigen::Vector2d px;
  Eigen::Vector3d in_board;
  // The markers this point comes from: ChArUco, the one or two adjacent markers found (-1
  // for none); grid, the point's own marker and -1. A marker rejected by the pose takes its
  // points with it when no other marker supports them.
  std::array<int, 2> marker_ids{-1, -1};
};

struct BoardMarker {
  MarkerDetection detection;
  MarkerCornersInBoard corners_in_board;
};

struct BoardDetection {
  std::vector<BoardPoint> points;    // sorted by id
  std::vector<BoardMarker> markers;  // the board's markers found, sorted by id
};

class BoardDetector {
 public:
  // Throws InvalidArgument for a bad board spec or bad options.
  explicit BoardDetector(BoardSpec board, BoardDetectorOptions options = {});

  // Detects the markers and then the board. Nothing found is an empty detection.
  BoardDetection detect(const GrayImageView& image) const;
  // The board from markers already detected (of any families; the board's are used).
  BoardDetection detect(const GrayImageView& image,
                        const std::vector<MarkerDetection>& markers) const;

  const BoardSpec& board() const { return board_; }

 private:
  BoardSpec board_;
  BoardDetectorOptions options_;
  MarkerDetector marker_detector_;
  std::vector<MarkerCornersInBoard> marker_corners_in_board_;
};

}  // namespace waymark
