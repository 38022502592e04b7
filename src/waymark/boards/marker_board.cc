#include <waymark/boards/marker_board.h>

#include <cmath>
#include <type_traits>

#include <waymark/core/error.h>
#include <waymark/markers/family.h>
#include <waymark/markers/marker_geometry.h>

namespace waymark {
namespace {

void require(bool ok, const std::string& message) {
  if (!ok) throw InvalidArgument("grid board: " + message);
}

// The marker of side `side_m` centred on (x, y) of the board frame.
MarkerCornersInBoard marker_at(double x_m, double y_m, double side_m) {
  MarkerCornersInBoard corners = marker_corners_in_marker(side_m);
  for (Eigen::Vector3d& corner : corners) corner += Eigen::Vector3d(x_m, y_m, 0);
  return corners;
}

std::vector<MarkerCornersInBoard> charuco_markers(const CharucoBoardSpec& board) {
  board.validate();
  std::vector<MarkerCornersInBoard> markers;
  for (int id = 0; id < board.marker_count(); ++id) {
    const Eigen::Vector2i square = charuco_marker_square(board, id);
    markers.push_back(marker_at((square.x() + 0.5 - 0.5 * board.squares_x) * board.square_m,
                                (0.5 * board.squares_y - square.y() - 0.5) * board.square_m,
                                board.marker_m));
  }
  return markers;
}

std::vector<MarkerCornersInBoard> grid_markers(const GridBoardSpec& board) {
  board.validate();
  const double pitch_m = board.marker_m + board.gap_m;
  std::vector<MarkerCornersInBoard> markers;
  for (int row = 0; row < board.markers_y; ++row) {
    for (int col = 0; col < board.markers_x; ++col) {
      markers.push_back(marker_at((col - 0.5 * (board.markers_x - 1)) * pitch_m,
                                  (0.5 * (board.markers_y - 1) - row) * pitch_m, board.marker_m));
    }
  }
  return markers;
}

}  // namespace

void GridBoardSpec::validate() const {
  require(markers_x <= kMaxMarkersPerSide && markers_y <= kMaxMarkersPerSide,
          std::to_string(markers_x) + "x" + std::to_string(markers_y) +
              " markers is too large: at most " + std::to_string(kMaxMarkersPerSide) +
              " markers a side");
  require(markers_x >= 1 && markers_y >= 1 && marker_count() >= 2,
          "it needs at least 2 markers, got " + std::to_string(markers_x) + "x" +
              std::to_string(markers_y));
  require(std::isfinite(marker_m) && marker_m > 0, "marker_m must be positive");
  require(std::isfinite(gap_m) && gap_m > 0, "gap_m must be positive");
  const MarkerFamily& markers = marker_family(family);  // throws for an unknown name
  require(markers.code_count() >= marker_count(),
          family + " has " + std::to_string(markers.code_count()) + " ids, too few for the " +
              std::to_string(marker_count()) + " markers of a " + std::to_string(markers_x) + "x" +
              std::to_string(markers_y) + " board");
}

Eigen::Vector2i charuco_marker_square(const CharucoBoardSpec& board, int id) {
  // Row r holds the white squares (r + c odd): floor(squares_x / 2) or ceil of it, alternately,
  // starting with floor on the top row, whose first square is black.
  int first = 0;
  for (int row = 0; row < board.squares_y; ++row) {
    const int col0 = (row + 1) % 2;
    const int count = (board.squares_x - col0 + 1) / 2;
    if (id < first + count) return {col0 + 2 * (id - first), row};
    first += count;
  }
  throw InvalidArgument("charuco board: marker id " + std::to_string(id) + " is not on the board");
}

std::vector<MarkerCornersInBoard> marker_corners_in_board(const BoardSpec& board) {
  return std::visit(
      [](const auto& spec) {
        if constexpr (std::is_same_v<std::decay_t<decltype(spec)>, CharucoBoardSpec>) {
          return charuco_markers(spec);
        } else {
          return grid_markers(spec);
        }
      },
      board);
}

std::vector<Eigen::Vector3d> charuco_corners_in_board(const CharucoBoardSpec& board) {
  board.validate();
  std::vector<Eigen::Vector3d> corners;
  for (int row = 1; row < board.squares_y; ++row) {
    for (int col = 1; col < board.squares_x; ++col) {
      corners.emplace_back((col - 0.5 * board.squares_x) * board.square_m,
                           (0.5 * board.squares_y - row) * board.square_m, 0);
    }
  }
  return corners;
}

const std::string& board_family(const BoardSpec& board) {
  return std::visit([](const auto& spec) -> const std::string& { return spec.family; }, board);
}

}  // namespace waymark
