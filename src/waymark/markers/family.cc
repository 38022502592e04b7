#include <waymark/markers/family.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <waymark/core/error.h>
#include <waymark/markers/internal/family_table.h>

namespace waymark {
namespace {

// A generated table that breaks its own invariants: regenerating is the fix, not the user's input.
[[noreturn]] void bad_table(std::string_view name, const std::string& why) {
  throw FormatError("marker table " + std::string(name) + ": " + why +
                    "; regenerate src/waymark/markers/tables with generate_tables.py");
}

MarkerCellKind kind_of(char c, std::string_view name) {
  switch (c) {
    case '#':
      return MarkerCellKind::kBlack;
    case '.':
      return MarkerCellKind::kWhite;
    case 'd':
      return MarkerCellKind::kData;
    case 'x':
      return MarkerCellKind::kEither;
    default:
      bad_table(name, std::string("unknown cell map character '") + c + "'");
  }
}

// Levenshtein distance, to suggest the name a user probably meant.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1] ? 1 : 0)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

const std::vector<MarkerFamily>& all_families() {
  static const std::vector<MarkerFamily> families = [] {
    std::vector<MarkerFamily> built;
    for (const internal::FamilyTable* table : internal::family_tables()) built.emplace_back(*table);
    return built;
  }();
  return families;
}

}  // namespace

MarkerFamily::MarkerFamily(const internal::FamilyTable& table)
    : name_(table.name),
      source_file_(table.source_file),
      provenance_(table.provenance),
      bit_count_(table.bit_count),
      min_hamming_(table.min_hamming),
      grid_cells_(table.grid_cells),
      border_offset_cells_(table.border_offset_cells),
      border_side_cells_(table.border_side_cells),
      border_polarity_(table.border_white_inside ? BorderPolarity::kWhiteInside
                                                 : BorderPolarity::kBlackInside),
      codes_(table.codes) {
  const int w = grid_cells_;
  if (bit_count_ < 1 || bit_count_ > 64 || static_cast<int>(table.bit_cells.size()) != bit_count_) {
    bad_table(name_, "bit count does not match the bit cells");
  }
  if (w < 1 || table.cell_map.size() != static_cast<std::size_t>(w * w)) {
    bad_table(name_, "cell map is not grid_cells x grid_cells");
  }
  if (border_offset_cells_ < 0 || border_side_cells_ < 1 ||
      border_offset_cells_ + border_side_cells_ > w) {
    bad_table(name_, "border square lies outside the grid");
  }
  cell_kinds_.reserve(table.cell_map.size());
  for (const char c : table.cell_map) cell_kinds_.push_back(kind_of(c, name_));
  cell_bits_.assign(cell_kinds_.size(), -1);
  for (int bit = 0; bit < bit_count_; ++bit) {
    const MarkerCell cell{table.bit_cells[bit].x, table.bit_cells[bit].y};
    if (cell.x < 0 || cell.y < 0 || cell.x >= w || cell.y >= w) {
      bad_table(name_, "bit " + std::to_string(bit) + " lies outside the grid");
    }
    const std::size_t index = static_cast<std::size_t>(cell.y * w + cell.x);
    if (cell_kinds_[index] != MarkerCellKind::kData || cell_bits_[index] != -1) {
      bad_table(name_, "bit " + std::to_string(bit) + " is not on a free data cell");
    }
    cell_bits_[index] = bit;
    bit_cells_.push_back(cell);
  }
  if (std::count(cell_kinds_.begin(), cell_kinds_.end(), MarkerCellKind::kData) != bit_count_) {
    bad_table(name_, "a data cell holds no bit");
  }
  bool outer_ring_black = true;
  for (int y = 0; y < w; ++y) {
    for (int x = 0; x < w; ++x) {
      const MarkerCellKind kind = cell_kind(MarkerCell{x, y});
      const bool on_ring = x == 0 || y == 0 || x == w - 1 || y == w - 1;
      if (on_ring && kind != MarkerCellKind::kBlack) outer_ring_black = false;
      if (kind != MarkerCellKind::kData) {
        reference_cells_.push_back(ReferenceCell{MarkerCell{x, y}, kind == MarkerCellKind::kWhite,
                                                 kind == MarkerCellKind::kEither});
      }
    }
  }
  if (outer_ring_black) {
    for (int i = -1; i <= w; ++i) {
      reference_cells_.push_back(ReferenceCell{MarkerCell{i, -1}, true});
      reference_cells_.push_back(ReferenceCell{MarkerCell{i, w}, true});
      if (i >= 0 && i < w) {
        reference_cells_.push_back(ReferenceCell{MarkerCell{-1, i}, true});
        reference_cells_.push_back(ReferenceCell{MarkerCell{w, i}, true});
      }
    }
  }
  if (reference_cells_.size() > kMaxReferenceCells) bad_table(name_, "too many reference cells");
  const std::uint64_t too_wide = bit_count_ == 64 ? 0 : ~std::uint64_t{0} << bit_count_;
  for (const std::uint64_t code : codes_) {
    if ((code & too_wide) != 0) bad_table(name_, "a code has more bits than the family");
  }
  // After r quarter turns, the cell of bit j shows what the original marker had at the cell that
  // the turns carried onto it: undo one turn (x, y) -> (y, W-1-x) with (x, y) -> (W-1-y, x).
  for (int r = 1; r <= 3; ++r) {
    std::vector<int>& source = source_bit_[r - 1];
    source.resize(static_cast<std::size_t>(bit_count_));
    for (int j = 0; j < bit_count_; ++j) {
      MarkerCell cell = bit_cells_[static_cast<std::size_t>(j)];
      for (int turn = 0; turn < r; ++turn) cell = MarkerCell{w - 1 - cell.y, cell.x};
      const int original = bit_at(cell);
      if (original < 0) bad_table(name_, "the data cells do not map onto themselves when turned");
      source[static_cast<std::size_t>(j)] = original;
    }
  }
}

void MarkerFamily::throw_outside_grid(MarkerCell cell) const {
  throw InvalidArgument("cell (" + std::to_string(cell.x) + ", " + std::to_string(cell.y) +
                        ") is outside the " + std::to_string(grid_cells_) + "x" +
                        std::to_string(grid_cells_) + " grid of " + std::string(name_));
}

std::uint64_t MarkerFamily::code(int id) const {
  if (!has_id(id)) {
    throw InvalidArgument(
        "marker id " + std::to_string(id) + " is out of range: " + std::string(name_) + " has " +
        std::to_string(code_count()) + " ids (0.." + std::to_string(code_count() - 1) + ")");
  }
  return codes_[static_cast<std::size_t>(id)];
}

double MarkerFamily::random_match_fraction(int bits, int erased) const {
  // Codes matching one code: 2^erased for the unread bits, times sum over k <= bits of
  // C(read, k) for the errors among the read ones.
  const int read = bit_count_ - std::clamp(erased, 0, bit_count_);
  double within = 0;
  double choose = 1;  // C(read, k)
  for (int k = 0; k <= std::min(bits, read); ++k) {
    within += choose;
    choose = choose * (read - k) / (k + 1);
  }
  return std::min(1.0, 4.0 * code_count() * within / std::ldexp(1.0, read));
}

std::uint64_t MarkerFamily::rotate(std::uint64_t code, int quarter_turns) const {
  const int r = ((quarter_turns % 4) + 4) % 4;
  if (r == 0) return code;
  const std::vector<int>& source = source_bit_[r - 1];
  std::uint64_t rotated = 0;
  for (int j = 0; j < bit_count_; ++j) {
    const int shift = bit_count_ - 1 - source[static_cast<std::size_t>(j)];
    rotated = (rotated << 1) | ((code >> shift) & 1u);
  }
  return rotated;
}

const MarkerFamily& marker_family(std::string_view name) {
  for (const MarkerFamily& family : all_families()) {
    if (family.name() == name) return family;
  }
  std::string known;
  std::string_view closest;
  std::size_t closest_distance = 0;
  for (const std::string_view candidate : marker_family_names()) {
    known += (known.empty() ? "" : ", ") + std::string(candidate);
    const std::size_t distance = edit_distance(name, candidate);
    if (closest.empty() || distance < closest_distance) {
      closest = candidate;
      closest_distance = distance;
    }
  }
  throw InvalidArgument("unknown marker family '" + std::string(name) + "' (did you mean " +
                        std::string(closest) + "?); known families: " + known);
}

std::span<const std::string_view> marker_family_names() {
  static const std::vector<std::string_view> names = [] {
    std::vector<std::string_view> listed;
    for (const internal::FamilyTable* table : internal::family_tables()) {
      listed.push_back(table->name);
    }
    return listed;
  }();
  return names;
}

}  // namespace waymark
