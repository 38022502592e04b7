#pragma once
// The geometry of boards of markers, in OpenCV 4.6's layouts so that a board made by OpenCV and
// one given here are the same board:
//   * ChArUco (CharucoBoardSpec, charuco_print.h; cv::aruco::CharucoBoard::create(squaresX,
//     squaresY, squareLength, markerLength, dictionary)): markers 0, 1, ... in the white squares
//     row by row from the top-left, and (squares_x - 1) * (squares_y - 1) inner chessboard corners
//     whose ids run row by row from the top-left inner corner as printed (OpenCV's
//     chessboardCorners and interpolateCornersCharuco's ids).
//   * Grid (GridBoardSpec; cv::aruco::GridBoard::create(markersX, markersY, markerLength,
//     markerSeparation, dictionary)): markers_x x markers_y markers, ids 0, 1, ... row by row
//     from the top-left, `gap_m` of white between neighbours.
// Points are in the board frame of every planar target (docs/ARCHITECTURE.md): origin at the
// centre of the squares (ChArUco) or of the markers' extent (grid), x right, y up as printed,
// z out of the face. Marker corners come TL, TR, BR, BL as printed.

#include <array>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include <waymark/boards/charuco_print.h>

namespace waymark {

struct GridBoardSpec {
  static constexpr int kMaxMarkersPerSide = 256;
  int markers_x = 5;  // markers per row, 1..kMaxMarkersPerSide
  int markers_y = 7;  // markers per column, 1..kMaxMarkersPerSide; at least 2 markers in all
  double marker_m = 0.04;
  double gap_m = 0.01;                   // white between neighbouring markers, > 0
  std::string family = "aruco_6x6_250";  // family.h name; it needs marker_count() ids

  int marker_count() const { return markers_x * markers_y; }
  // Throws InvalidArgument naming the first bad field.
  void validate() const;
};

// A board of markers: which of the two kinds, with its spec.
using BoardSpec = std::variant<CharucoBoardSpec, GridBoardSpec>;

using MarkerCornersInBoard = std::array<Eigen::Vector3d, 4>;

// Every marker's corners, indexed by id. The spec is validated (InvalidArgument).
std::vector<MarkerCornersInBoard> marker_corners_in_board(const BoardSpec& board);

// A ChArUco board's inner chessboard corners, indexed by OpenCV's corner id.
std::vector<Eigen::Vector3d> charuco_corners_in_board(const CharucoBoardSpec& board);

// The square (column, row from the top-left as printed) that ChArUco marker `id` sits in.
Eigen::Vector2i charuco_marker_square(const CharucoBoardSpec& board, int id);

const std::string& board_family(const BoardSpec& board);

}  // namespace waymark
