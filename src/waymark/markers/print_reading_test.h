#pragma once
// Test helper (not installed): what one family's sampler reads from an ideal print of another
// family's marker whose border square has the same side in cells and lies where its own would.

#include <cstdint>

#include <waymark/markers/family.h>
#include <waymark/markers/foreign_codes.h>

namespace waymark::test {

struct PrintReading {
  std::uint64_t code = 0;  // in the seer's bit order
  ReferenceColours references;
};

// Cell (x, y) of the seer's grid is cell (x + shift, y + shift) of the other's, shift the
// difference of their border offsets; outside the other's grid lies its white quiet zone.
inline MarkerCell cell_of_other(const MarkerFamily& seer, const MarkerFamily& other,
                                const MarkerCell& cell) {
  const int shift = other.border_offset_cells() - seer.border_offset_cells();
  return MarkerCell{cell.x + shift, cell.y + shift};
}

inline bool inside(const MarkerFamily& family, const MarkerCell& cell) {
  return cell.x >= 0 && cell.y >= 0 && cell.x < family.grid_cells() && cell.y < family.grid_cells();
}

// `printed`: the other family's code as printed (turned as it is seen).
inline PrintReading read_print(const MarkerFamily& seer, const MarkerFamily& other,
                               std::uint64_t printed) {
  const auto white_at = [&](const MarkerCell& cell) {
    const MarkerCell there = cell_of_other(seer, other, cell);
    return !inside(other, there) || other.is_white(printed, there);
  };
  PrintReading reading;
  reading.code = seer.read_code(white_at);
  const auto references = seer.reference_cells();
  for (std::size_t i = 0; i < references.size(); ++i) {
    reading.references[i] = white_at(references[i].cell);
  }
  settle_either_cells(seer, reading.references);
  return reading;
}

}  // namespace waymark::test
