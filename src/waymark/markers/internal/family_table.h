#pragma once
// The raw, generated description of one marker family, as written by
// markers/tables/generate_tables.py. Only MarkerFamily reads it; users see MarkerFamily.

#include <cstdint>
#include <span>
#include <string_view>

namespace waymark::internal {

// One data bit's cell in the printed grid: column x (0 = left), row y (0 = top).
struct TableCell {
  std::int8_t x;
  std::int8_t y;
};

struct FamilyTable {
  std::string_view name;         // waymark family name, e.g. "apriltag_36h11"
  std::string_view source_file;  // the dictionaries JSON it was generated from
  std::string_view provenance;   // origin, version and licence of the code list
  int bit_count;
  int min_hamming;  // rotation-aware minimum distance, computed over the whole set
  int grid_cells;   // side of the printed square in cells
  // grid_cells rows of grid_cells characters, top row first: '#' black, '.' white, 'd' data.
  std::string_view cell_map;
  std::span<const TableCell> bit_cells;  // bit_cells[i] holds bit i; bit 0 is the code's MSB
  int border_offset_cells;  // the detectable border square, in cells from the top-left corner
  int border_side_cells;
  bool border_white_inside;  // true for AprilTag's reversed borders (light square on dark ring)
  std::span<const std::uint64_t> codes;  // id k is codes[k]; a set bit is a white cell
};

// Every generated family, in the order marker_family_names() lists them (tables/registry.cc).
std::span<const FamilyTable* const> family_tables();

}  // namespace waymark::internal
