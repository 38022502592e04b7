#include <waymark/markers/foreign_codes.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include <waymark/core/error.h>
#include <waymark/markers/internal/hamming_index.h>
#include <waymark/markers/internal/turned_codes.h>

namespace waymark {

struct ForeignCodes::Group {
  struct Entry {
    const MarkerFamily* family = nullptr;
    int id = 0;
  };
  // index.code(e) is the extended code of entries[e]'s print.
  internal::HammingIndex index;
  std::vector<Entry> entries;
};

namespace {

// What `seer`'s sampler reads from an ideal print of `printed` whose border square it takes for
// its own: each of its data bits and reference cells comes from one cell of the print (the cell
// under its centre; outside the printed square, the white quiet zone). Every source is one bit
// of the printed code or a fixed colour, so the reading is an OR over the printed code's bytes of
// tabled contributions, a few lookups per print.
class PrintReader {
 public:
  PrintReader(const MarkerFamily& seer, const MarkerFamily& printed)
      : bytes_((printed.bit_count() + 7) / 8),
        code_table_(static_cast<std::size_t>(bytes_) * 256, 0),
        reference_table_(static_cast<std::size_t>(bytes_) * 256) {
    // A seer's cell centre in units of its border square, then in the printed grid's cells.
    const double scale =
        static_cast<double>(printed.border_side_cells()) / seer.border_side_cells();
    const auto source_of = [&](const MarkerCell& cell) -> std::pair<int, bool> {
      const auto printed_cell = [&](int v) {
        return static_cast<int>(std::floor(printed.border_offset_cells() +
                                           (v + 0.5 - seer.border_offset_cells()) * scale));
      };
      const MarkerCell there{printed_cell(cell.x), printed_cell(cell.y)};
      const int w = printed.grid_cells();
      if (there.x < 0 || there.y < 0 || there.x >= w || there.y >= w) return {-1, true};
      const int bit = printed.bit_at(there);
      if (bit >= 0) return {printed.bit_count() - 1 - bit, false};  // the code's bit position
      return {-1, printed.cell_kind(there) == MarkerCellKind::kWhite};
    };
    const auto add = [&](const MarkerCell& cell, auto&& set_constant, auto&& set_in_table) {
      const auto [position, white] = source_of(cell);
      if (position < 0) {
        if (white) set_constant();
        return;
      }
      const int byte = position / 8;
      for (int v = 0; v < 256; ++v) {
        if ((v >> (position % 8)) & 1) set_in_table(static_cast<std::size_t>(byte * 256 + v));
      }
    };
    const auto bit_cells = seer.bit_cells();
    for (std::size_t j = 0; j < bit_cells.size(); ++j) {
      const std::uint64_t bit = std::uint64_t{1} << (bit_cells.size() - 1 - j);
      add(
          bit_cells[j], [&] { code_constant_ |= bit; },
          [&](std::size_t i) { code_table_[i] |= bit; });
    }
    const auto references = seer.reference_cells();
    for (std::size_t i = 0; i < references.size(); ++i) {
      add(
          references[i].cell, [&] { reference_constant_.set(i); },
          [&](std::size_t t) { reference_table_[t].set(i); });
    }
  }

  std::uint64_t code(std::uint64_t printed_code) const {
    std::uint64_t code = code_constant_;
    for (int b = 0; b < bytes_; ++b) code |= code_table_[slot(b, printed_code)];
    return code;
  }
  ReferenceColours references(std::uint64_t printed_code) const {
    ReferenceColours colours = reference_constant_;
    for (int b = 0; b < bytes_; ++b) colours |= reference_table_[slot(b, printed_code)];
    return colours;
  }

 private:
  static std::size_t slot(int byte, std::uint64_t code) {
    return static_cast<std::size_t>(byte) * 256 + ((code >> (8 * byte)) & 0xff);
  }
  int bytes_;
  std::uint64_t code_constant_ = 0;
  std::vector<std::uint64_t> code_table_;
  ReferenceColours reference_constant_;
  std::vector<ReferenceColours> reference_table_;
};

// Whether `family` is printed alike by another family: the ArUco dictionaries aruco_NxN_50 .. _250
// are the first codes of aruco_NxN_1000, whose prints stand for theirs.
bool is_prefix_of_another(const MarkerFamily& family) {
  for (const std::string_view name : marker_family_names()) {
    const MarkerFamily& other = marker_family(name);
    if (other.code_count() > family.code_count() && other.grid_cells() == family.grid_cells() &&
        other.bit_count() == family.bit_count() &&
        std::equal(family.codes().begin(), family.codes().end(), other.codes().begin())) {
      return true;
    }
  }
  return false;
}

// Whether a marker of `other` gives the quads that `family`'s detector looks for: the border
// squares' polarity must agree. Families with a black border (all have the border as their
// printed square) are sampled by each other at every size ratio, so a 4x4 code can read as a 6x6
// one; AprilTag's reversed borders only with the same side in cells, where their large sets
// (tens of thousands of codes each) overlap.
bool can_pass_for(const MarkerFamily& other, const MarkerFamily& family) {
  if (other.border_polarity() != family.border_polarity()) return false;
  return family.border_polarity() == BorderPolarity::kBlackInside ||
         other.border_side_cells() == family.border_side_cells();
}

}  // namespace

ReferenceColours printed_reference_colours(const MarkerFamily& family) {
  ReferenceColours colours;
  const auto cells = family.reference_cells();
  for (std::size_t i = 0; i < cells.size(); ++i) colours[i] = cells[i].white;
  return colours;
}

void settle_either_cells(const MarkerFamily& family, ReferenceColours& colours) {
  const auto cells = family.reference_cells();
  int white = 0;
  int either = 0;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (!cells[i].either) continue;
    ++either;
    if (colours[i]) ++white;
  }
  if (2 * white <= either) return;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (cells[i].either) colours.flip(i);
  }
}

ForeignCodes::ForeignCodes(const MarkerFamily& family, int planned_distance)
    : own_references_(printed_reference_colours(family)) {
  // The family's own prints, to leave out the foreign ones equal to them.
  const internal::HammingIndex own(internal::turned_codes(family), family.bit_count(), 0);
  struct Print {
    std::uint64_t code;
    ReferenceColours references;
    Group::Entry entry;
  };
  std::array<std::vector<Print>, 2> prints;  // same scale, other scale
  for (const std::string_view name : marker_family_names()) {
    const MarkerFamily& other = marker_family(name);
    if (&other == &family || !can_pass_for(other, family) || is_prefix_of_another(other)) continue;
    const bool other_scale = other.border_side_cells() != family.border_side_cells();
    const PrintReader reader(family, other);
    const std::vector<std::uint64_t> printed = internal::turned_codes(other);
    for (std::size_t e = 0; e < printed.size(); ++e) {
      const std::uint64_t code = reader.code(printed[e]);
      ReferenceColours references = reader.references(printed[e]);
      settle_either_cells(family, references);
      if (references == own_references_ && own.nearest(code, 0)) continue;  // the same marker
      prints[other_scale ? 1 : 0].push_back(
          Print{code, references, Group::Entry{&other, static_cast<int>(e / 4)}});
    }
  }
  // Reference cells where the prints differ among themselves become bits of the indexed codes;
  // on the others every print shows one colour (most often the family's own).
  ReferenceColours varying;
  bool first = true;
  for (const auto& group : prints) {
    for (const Print& print : group) {
      if (first) common_references_ = print.references;
      varying |= print.references ^ common_references_;
      first = false;
    }
  }
  for (std::size_t i = 0; i < family.reference_cells().size(); ++i) {
    if (varying[i]) varying_references_.push_back(i);
  }
  varying_mask_ = varying;
  const int code_bits = family.bit_count() + static_cast<int>(varying_references_.size());
  if (code_bits > 64) {
    throw FormatError("foreign prints of " + std::string(family.name()) + " vary on " +
                      std::to_string(varying_references_.size()) +
                      " reference cells, more than a 64-bit code holds beside its " +
                      std::to_string(family.bit_count()) + " data bits");
  }
  groups_.resize(prints.size());
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    std::vector<std::uint64_t> codes;
    codes.reserve(prints[g].size());
    for (const Print& print : prints[g]) {
      codes.push_back(extended_code(print.code, print.references));
      groups_[g].entries.push_back(print.entry);
    }
    groups_[g].index = internal::HammingIndex(std::move(codes), code_bits, planned_distance);
  }
}

ForeignCodes::~ForeignCodes() = default;
ForeignCodes::ForeignCodes(ForeignCodes&&) noexcept = default;
ForeignCodes& ForeignCodes::operator=(ForeignCodes&&) noexcept = default;

std::uint64_t ForeignCodes::extended_code(std::uint64_t code,
                                          const ReferenceColours& references) const {
  for (const std::size_t i : varying_references_) code = (code << 1) | (references[i] ? 1u : 0u);
  return code;
}

std::size_t ForeignCodes::size() const {
  return groups_[0].entries.size() + groups_[1].entries.size();
}

std::optional<ForeignMatch> ForeignCodes::rival(std::uint64_t sampled_code,
                                                const ReferenceColours& sampled_references,
                                                int reading_distance) const {
  // Reference cells where all foreign prints show one colour add the same to every print's
  // distance; the others are bits of the indexed code.
  const int shared_mismatch =
      static_cast<int>(((sampled_references ^ common_references_) & ~varying_mask_).count());
  const std::uint64_t code = extended_code(sampled_code, sampled_references);
  std::optional<ForeignMatch> best;
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    // Prints at another scale must explain the cells strictly better (file comment).
    const int radius = reading_distance - (g == 1 ? 1 : 0) - shared_mismatch;
    const std::optional<internal::HammingIndex::Nearest> nearest =
        groups_[g].index.nearest(code, radius);
    if (!nearest) continue;
    const int distance = nearest->distance + shared_mismatch;
    if (!best || distance < best->distance) {
      const Group::Entry& entry = groups_[g].entries[nearest->entry];
      best = ForeignMatch{entry.family, entry.id, distance};
    }
  }
  return best;
}

}  // namespace waymark
