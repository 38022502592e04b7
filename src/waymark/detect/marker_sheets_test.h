#pragma once
// Test helper (not installed): many markers of one family drawn exactly (whole pixels per cell)
// and tiled on one image, for tests that go through every id of a family.

#include <array>
#include <cstdint>
#include <cstring>
#include <map>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <waymark/markers/family.h>

namespace waymark::test {

constexpr int kSheetTilesPerRow = 64;

struct MarkerSheet {
  cv::Mat gray;
  int px_per_cell = 0;
  int pitch_px = 0;  // tile side: the printed square plus the quiet zone shared with a neighbour
  int first_id = 0;
  int turns = 0;
  std::map<int, std::array<Eigen::Vector2d, 4>> truth;  // id -> TL, TR, BR, BL as printed

  // The id drawn in the tile under pixel `p`.
  int id_at(const Eigen::Vector2d& p) const {
    const int column = static_cast<int>((p.x() - px_per_cell) / pitch_px);
    const int row = static_cast<int>((p.y() - px_per_cell) / pitch_px);
    return first_id + row * kSheetTilesPerRow + column;
  }
};

// Markers first_id .. first_id + count - 1 of `family`, each turned by `turns` quarter turns
// counter-clockwise, with a quiet zone of one cell shared with their neighbours. `either_white`
// draws the kEither cells white, as AprilTag's apriltag-imgs and ViSP do for tagCircle families.
inline MarkerSheet draw_marker_sheet(const MarkerFamily& family, int first_id, int count,
                                     int px_per_cell, int turns = 0, bool either_white = false) {
  const int cells = family.grid_cells();
  MarkerSheet sheet;
  sheet.px_per_cell = px_per_cell;
  sheet.pitch_px = (cells + 1) * px_per_cell;
  sheet.first_id = first_id;
  sheet.turns = turns;
  const int rows = (count + kSheetTilesPerRow - 1) / kSheetTilesPerRow;
  sheet.gray = cv::Mat(rows * sheet.pitch_px + px_per_cell,
                       kSheetTilesPerRow * sheet.pitch_px + px_per_cell, CV_8UC1, cv::Scalar(255));
  for (int i = 0; i < count; ++i) {
    const int id = first_id + i;
    const int ox = px_per_cell + (i % kSheetTilesPerRow) * sheet.pitch_px;
    const int oy = px_per_cell + (i / kSheetTilesPerRow) * sheet.pitch_px;
    const std::uint64_t code = family.rotate(family.code(id), turns);
    for (int y = 0; y < cells; ++y) {
      for (int x = 0; x < cells; ++x) {
        const MarkerCell cell{x, y};
        if (family.is_white(code, cell)) continue;
        if (either_white && family.cell_kind(cell) == MarkerCellKind::kEither) continue;
        for (int r = 0; r < px_per_cell; ++r) {
          std::memset(sheet.gray.ptr<std::uint8_t>(oy + y * px_per_cell + r) + ox + x * px_per_cell,
                      0, static_cast<std::size_t>(px_per_cell));
        }
      }
    }
    // The printed corners as seen: TL, TR, BR, BL of the drawn (turned) square, then shifted so
    // that entry k is the marker's own corner k.
    const double side = cells * px_per_cell;
    const Eigen::Vector2d tl(ox - 0.5, oy - 0.5);
    const std::array<Eigen::Vector2d, 4> drawn = {tl, tl + Eigen::Vector2d(side, 0),
                                                  tl + Eigen::Vector2d(side, side),
                                                  tl + Eigen::Vector2d(0, side)};
    // A counter-clockwise turn brings the marker's top-left corner to the drawn bottom-left.
    std::array<Eigen::Vector2d, 4> corners;
    const int t = ((turns % 4) + 4) % 4;
    for (int k = 0; k < 4; ++k)
      corners[static_cast<std::size_t>(k)] = drawn[static_cast<std::size_t>((k + 4 - t) % 4)];
    sheet.truth[id] = corners;
  }
  return sheet;
}

}  // namespace waymark::test
