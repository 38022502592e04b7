#include <waymark/boards/board_detector.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <type_traits>

#include <waymark/boards/internal/corner_refinement.h>
#include <waymark/boards/internal/x_junction.h>
#include <waymark/core/error.h>
#include <waymark/core/homography.h>

namespace waymark {
namespace {

MarkerDetectorOptions marker_options_for(const BoardSpec& board, MarkerDetectorOptions options) {
  options.families = {board_family(board)};
  return options;
}

// The board's markers among `markers`: its family, ids on the board, each id seen once.
std::vector<BoardMarker> board_markers(const std::vector<MarkerDetection>& markers,
                                       const std::string& family,
                                       const std::vector<MarkerCornersInBoard>& corners_in_board) {
  std::map<int, int> seen;  // id -> how many times
  for (const MarkerDetection& m : markers) {
    if (m.family->name() == family && m.id >= 0 &&
        m.id < static_cast<int>(corners_in_board.size())) {
      ++seen[m.id];
    }
  }
  std::vector<BoardMarker> found;
  for (const MarkerDetection& m : markers) {
    if (m.family->name() != family) continue;
    const auto it = seen.find(m.id);
    if (it != seen.end() && it->second == 1) found.push_back({m, corners_in_board[m.id]});
  }
  std::sort(found.begin(), found.end(), [](const BoardMarker& a, const BoardMarker& b) {
    return a.detection.id < b.detection.id;
  });
  return found;
}

std::vector<BoardPoint> grid_points(const std::vector<BoardMarker>& markers) {
  std::vector<BoardPoint> points;
  for (const BoardMarker& m : markers) {
    for (int k = 0; k < 4; ++k) {
      points.push_back({4 * m.detection.id + k,
                        m.detection.corners_px[k],
                        m.corners_in_board[k],
                        {m.detection.id, -1}});
    }
  }
  return points;
}

// Where one adjacent marker puts a chessboard corner, and how far that corner is from the
// marker's nearest corner (the clear white gap the refinement window must stay inside), px.
struct CornerPrediction {
  Eigen::Vector2d px;
  double clearance_px = 0;
};

std::optional<CornerPrediction> predict_from_marker(const BoardMarker& marker,
                                                    const Eigen::Vector3d& corner_in_board) {
  std::array<Eigen::Vector2d, 4> in_board;
  for (int k = 0; k < 4; ++k) in_board[k] = marker.corners_in_board[k].head<2>();
  const std::optional<Homography> image_from_board =
      Homography::from_points(in_board, marker.detection.corners_px);
  if (!image_from_board) return std::nullopt;
  CornerPrediction prediction{image_from_board->map(corner_in_board.head<2>()),
                              std::numeric_limits<double>::infinity()};
  if (!prediction.px.allFinite()) return std::nullopt;
  for (const Eigen::Vector2d& corner_px : marker.detection.corners_px) {
    prediction.clearance_px = std::min(prediction.clearance_px, (corner_px - prediction.px).norm());
  }
  return prediction;
}

}  // namespace

void BoardDetectorOptions::validate() const {
  markers.validate();
  if (!(max_corner_shift_fraction > 0 && max_corner_shift_fraction <= 1)) {
    throw InvalidArgument("board detector: max_corner_shift_fraction must be in (0, 1], got " +
                          std::to_string(max_corner_shift_fraction));
  }
  if (!(min_corner_contrast > 0 && min_corner_contrast <= 255)) {
    throw InvalidArgument("board detector: min_corner_contrast must be in (0, 255], got " +
                          std::to_string(min_corner_contrast));
  }
}

BoardDetector::BoardDetector(BoardSpec board, BoardDetectorOptions options)
    : board_(std::move(board)),
      options_(std::move(options)),
      marker_detector_(marker_options_for(board_, options_.markers)),
      marker_corners_in_board_(marker_corners_in_board(board_)) {
  options_.validate();
}

BoardDetection BoardDetector::detect(const GrayImageView& image) const {
  return detect(image, marker_detector_.detect(image));
}

BoardDetection BoardDetector::detect(const GrayImageView& image,
                                     const std::vector<MarkerDetection>& markers) const {
  BoardDetection detection;
  detection.markers = board_markers(markers, board_family(board_), marker_corners_in_board_);
  const auto* charuco = std::get_if<CharucoBoardSpec>(&board_);
  if (!charuco) {
    detection.points = grid_points(detection.markers);
    return detection;
  }
  // Found markers by the square they sit in.
  std::vector<const BoardMarker*> marker_in_square(charuco->squares_x * charuco->squares_y,
                                                   nullptr);
  for (const BoardMarker& m : detection.markers) {
    const Eigen::Vector2i square = charuco_marker_square(*charuco, m.detection.id);
    marker_in_square[square.y() * charuco->squares_x + square.x()] = &m;
  }
  const std::vector<Eigen::Vector3d> corners_in_board = charuco_corners_in_board(*charuco);
  internal::CornerRefiner refiner;
  const int corner_cols = charuco->squares_x - 1;
  for (int id = 0; id < static_cast<int>(corners_in_board.size()); ++id) {
    // Inner corner (col, row) is the bottom-right corner of square (col, row) as printed; of
    // the four squares around it, the two white ones carry the markers that predict it.
    const int col = id % corner_cols;
    const int row = id / corner_cols;
    const int white_col = (row + col) % 2 == 0 ? col + 1 : col;
    const BoardMarker* const adjacent[2] = {
        marker_in_square[row * charuco->squares_x + white_col],
        marker_in_square[(row + 1) * charuco->squares_x + (2 * col + 1 - white_col)]};
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    double clearance_px = std::numeric_limits<double>::infinity();
    BoardPoint point{id, {}, corners_in_board[id], {-1, -1}};
    int predictions = 0;
    for (const BoardMarker* m : adjacent) {
      if (!m) continue;
      const std::optional<CornerPrediction> p = predict_from_marker(*m, corners_in_board[id]);
      if (!p) continue;
      sum += p->px;
      clearance_px = std::min(clearance_px, p->clearance_px);
      point.marker_ids[predictions++] = m->detection.id;
    }
    if (predictions == 0) continue;
    const Eigen::Vector2d predicted_px = sum / predictions;
    // The round window and the X-junction ring stay inside the white gap: past it the marker's
    // own corner and edges would pull the fit.
    internal::CornerRefinementOptions refinement;
    refinement.half_window_px =
        std::clamp(static_cast<int>(0.6 * clearance_px), 2, internal::kMaxRefinementHalfWindowPx);
    const std::optional<Eigen::Vector2d> refined = refiner.refine(image, predicted_px, refinement);
    if (!refined ||
        (*refined - predicted_px).norm() > options_.max_corner_shift_fraction * clearance_px) {
      continue;
    }
    const double ring_px = std::clamp(0.5 * clearance_px, 1.5, 8.0);
    if (!internal::classify_x_junction_ring(image, *refined, ring_px,
                                            options_.min_corner_contrast)) {
      continue;
    }
    point.px = *refined;
    detection.points.push_back(point);
  }
  return detection;
}

}  // namespace waymark
