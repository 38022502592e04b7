#pragma once
// Square fiducial marker families: their codes and one layout description shared by ArUco and
// AprilTag, so the detector samples any family the same way.
//
// Family names. One grammar, all lower case, `<system>_<code set>`:
//   aruco_<N>x<N>_<COUNT>     OpenCV's DICT_<N>X<N>_<COUNT>: N x N data bits, the first COUNT
//                             codes (N = 4..7, COUNT = 50, 100, 250, 1000)
//   aruco_original            OpenCV's DICT_ARUCO_ORIGINAL (5x5 bits, 1024 codes)
//   aruco_mip_36h12           ArUco's ARUCO_MIP_36h12 (6x6 bits, min Hamming distance 12)
//   apriltag_<B>h<H>          AprilTag 3's tag<B>h<H> or tagStandard<B>h<H>: B data bits, min
//                             Hamming distance H (16h5, 25h9, 36h10, 36h11 classic; 41h12, 52h13
//                             tagStandard; the bit counts never collide, so no infix)
//   apriltag_circle<B>h<H>    AprilTag 3's tagCircle<B>h<H> (21h7, 49h12)
//   apriltag_custom<B>h<H>    AprilTag 3's tagCustom<B>h<H> (48h12)
//   artag                     ArUco's ARTAG table (ArUco's ids, not necessarily Fiala's)
// marker_family_names() lists them all.
//
// AprilTag printed by OpenCV. OpenCV's DICT_APRILTAG_16h5/25h9/36h10/36h11 hold the same ids as
// apriltag_16h5/25h9/36h10/36h11 but store and draw every marker rotated by 180 degrees. A tag
// printed by OpenCV is therefore the apriltag_* tag of the same id turned upside down (and without
// AprilTag's white ring): it decodes to the same id here, with rotation 2 relative to how OpenCV
// drew it, so the corner OpenCV calls top-left is our bottom-right; the marker frame differs from
// OpenCV's by a half turn about z. Tags printed by AprilTag's own tools (apriltag-imgs,
// apriltag_to_image) match ours exactly.
//
// Marker size (docs/ARCHITECTURE.md). A marker's size is the side of its printed square: the outer
// edge of its outermost cells, quiet zone excluded, for every family. The printed square is the
// grid of grid_cells() x grid_cells() cells:
//   * ArUco families and classic AprilTags (16h5 .. 36h11): the outer edge of the black border.
//     AprilTag's total_width counts one more ring of white cells; that ring is quiet zone, not
//     part of the square (apriltag_36h11: total_width 10, printed square 8 cells).
//   * tagStandard, tagCircle and tagCustom families ("reversed border"): the whole total_width
//     grid, because its outer ring holds data bits outside the black border (apriltag_41h12: 9
//     cells). Note that AprilTag's own tag size for these families is the border square
//     (width_at_border), not this one: a 41h12 printed 90 mm wide has an AprilTag size of 50 mm.
//     A marker spec takes that size as border=LENGTH (marker:apriltag_41h12:0:border=50mm is the
//     90 mm marker; marker_spec.h), and border_side_m() / printed_side_m() of marker_geometry.h
//     convert between the two.
//   * tagCircle families: the square circumscribes the circle; the cells outside the circle are
//     printed black as libapriltag's apriltag_to_image draws them (apriltag-imgs leaves them
//     transparent: either way the square's side is the same).
//
// The border square. A detector does not see the printed square but the black border: a square of
// border_side_cells() cells whose top-left corner is border_offset_cells() cells in from the
// printed square's top-left corner. For ArUco and classic AprilTags it is the printed square itself
// (a dark square on light paper). For reversed borders it is the inner edge of the black ring, a
// light square on a dark ring (apriltag_41h12: the 5-cell square centred in the 9-cell marker).

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace waymark {

namespace internal {
struct FamilyTable;
}

// A cell of a marker's printed grid: column x (0 = left), row y (0 = top), as printed.
struct MarkerCell {
  int x = 0;
  int y = 0;
  friend bool operator==(const MarkerCell&, const MarkerCell&) = default;
};

// What the printed grid holds at a cell. kEither: printed black (as libapriltag's
// apriltag_to_image draws it) but read as either colour, because other prints of the same marker
// leave it white: the tagCircle cells outside the circle, transparent in AprilTag's apriltag-imgs
// PNGs and white in ViSP's renders.
enum class MarkerCellKind { kBlack, kWhite, kData, kEither };

// A cell whose colour is known before the code is read: a fixed cell of the grid, or a cell of
// the quiet-zone ring just outside it (x or y = -1 or grid_cells()). `either` marks the kEither
// cells: all of them show one colour, black (`white` false, as printed) or all white, so their
// colour is known once most of them are seen.
struct ReferenceCell {
  MarkerCell cell;
  bool white = false;
  bool either = false;
};

// Which side of the border square's edge is dark.
enum class BorderPolarity {
  kBlackInside,  // a black square (or frame) on white: ArUco and classic AprilTag
  kWhiteInside,  // a white square on a black ring: AprilTag's reversed borders
};

class MarkerFamily {
 public:
  // No family has more reference cells than this (apriltag_circle49h12 and the 7x7 ArUco
  // families have the most: 72).
  static constexpr std::size_t kMaxReferenceCells = 128;

  // Families come from marker_family(); this constructor checks a generated table.
  explicit MarkerFamily(const internal::FamilyTable& table);

  std::string_view name() const { return name_; }
  int code_count() const { return static_cast<int>(codes_.size()); }
  int bit_count() const { return bit_count_; }
  // Rotation-aware minimum Hamming distance over the whole set: the smallest distance between two
  // codes under any of the four rotations, and between a code and its own 90/180/270 degree
  // rotations. 0 for aruco_original, whose id 1023 equals itself turned by 180 degrees.
  int min_hamming() const { return min_hamming_; }
  // (min_hamming - 1) / 2: up to this many bit errors, a code is closer to its true id and rotation
  // than to any other, so correction is unambiguous.
  int max_correctable_bits() const { return min_hamming_ > 0 ? (min_hamming_ - 1) / 2 : 0; }
  // The fraction of all bit_count()-bit codes within `bits` bit errors of some id in some
  // rotation, with `erased` of the bits unread (either value matches; the errors are counted on
  // the others). An upper bound (the union over ids and rotations), at most 1: how often a random
  // pattern, such as clutter sampled as a grid, reads as a marker with that much correction.
  // aruco_4x4_250: 1.5 % with 0 bits, 26 % with 1; apriltag_36h11: 1.5 % with 5.
  double random_match_fraction(int bits, int erased = 0) const;

  // Side of the printed square in cells.
  int grid_cells() const { return grid_cells_; }
  MarkerCellKind cell_kind(MarkerCell cell) const { return cell_kinds_[cell_index(cell)]; }
  // The cell that holds data bit `bit` (0 = the code's most significant bit).
  MarkerCell bit_cell(int bit) const { return bit_cells_[static_cast<std::size_t>(bit)]; }
  std::span<const MarkerCell> bit_cells() const { return bit_cells_; }
  // The bit a data cell holds, or -1 for a fixed cell.
  int bit_at(MarkerCell cell) const { return cell_bits_[cell_index(cell)]; }

  // The cells that tell a marker of this family from other patterns: every fixed cell of the
  // grid in row-major order (kEither cells marked `either`), then, where the printed square ends
  // in a black ring (ArUco, classic AprilTag), the ring of quiet-zone cells around it, which must
  // be light: that is what tells a marker from a dark patch of texture.
  std::span<const ReferenceCell> reference_cells() const { return reference_cells_; }

  // The detectable border square inside the printed square (see the file comment).
  int border_offset_cells() const { return border_offset_cells_; }
  int border_side_cells() const { return border_side_cells_; }
  BorderPolarity border_polarity() const { return border_polarity_; }

  // The code of `id`; throws InvalidArgument naming the family and its id range.
  std::uint64_t code(int id) const;
  std::span<const std::uint64_t> codes() const { return codes_; }
  bool has_id(int id) const { return id >= 0 && id < code_count(); }

  // Whether `cell` is printed white for a marker with `code`: the rendering rule. Inline: the
  // detector asks it hundreds of times per marker it reads.
  bool is_white(std::uint64_t code, MarkerCell cell) const {
    const std::size_t index = cell_index(cell);
    switch (cell_kinds_[index]) {
      case MarkerCellKind::kBlack:
      case MarkerCellKind::kEither:
        return false;
      case MarkerCellKind::kWhite:
        return true;
      case MarkerCellKind::kData:
        break;
    }
    return ((code >> (bit_count_ - 1 - cell_bits_[index])) & 1u) != 0;
  }

  // Reads a code in canonical bit order: bit i comes from is_white_at(bit_cell(i)). Sampling the
  // grid of a quad whose first corner is taken as top-left gives the marker's code rotated by the
  // quad's unknown rotation; code_lookup.h resolves it.
  template <typename IsWhiteAt>
  std::uint64_t read_code(IsWhiteAt&& is_white_at) const {
    std::uint64_t code = 0;
    for (const MarkerCell& cell : bit_cells_) {
      code = (code << 1) | (is_white_at(cell) ? 1u : 0u);
    }
    return code;
  }

  // The code read from the marker of `code` after the printed marker is turned by
  // `quarter_turns` x 90 degrees counter-clockwise as seen (any integer; taken modulo 4). A turn
  // moves cell (x, y) to (y, W-1-x) with W = grid_cells(), for every family; for AprilTag's
  // families this equals AprilTag 3's rotate90(), a cyclic shift of the code.
  std::uint64_t rotate(std::uint64_t code, int quarter_turns) const;

  // The dictionaries JSON this table was generated from, and the code list's origin and licence.
  std::string_view source_file() const { return source_file_; }
  std::string_view provenance() const { return provenance_; }

 private:
  // The cell's index in the row-major tables; throws InvalidArgument outside the grid.
  std::size_t cell_index(MarkerCell cell) const {
    if (cell.x < 0 || cell.y < 0 || cell.x >= grid_cells_ || cell.y >= grid_cells_) {
      throw_outside_grid(cell);
    }
    return static_cast<std::size_t>(cell.y * grid_cells_ + cell.x);
  }
  [[noreturn]] void throw_outside_grid(MarkerCell cell) const;

  std::string_view name_;
  std::string_view source_file_;
  std::string_view provenance_;
  int bit_count_;
  int min_hamming_;
  int grid_cells_;
  int border_offset_cells_;
  int border_side_cells_;
  BorderPolarity border_polarity_;
  std::span<const std::uint64_t> codes_;
  std::vector<MarkerCell> bit_cells_;
  std::vector<MarkerCellKind> cell_kinds_;  // row-major, grid_cells_^2
  std::vector<int> cell_bits_;              // row-major, -1 for fixed cells
  std::vector<ReferenceCell> reference_cells_;
  // source_bit_[r - 1][j]: the bit of the original code that bit j reads after r quarter turns.
  std::vector<int> source_bit_[3];
};

// The family called `name` (grammar above). Throws InvalidArgument listing the known names (and
// the closest one) when there is no such family.
const MarkerFamily& marker_family(std::string_view name);

// Every family name, in a fixed order: ArUco's, AprilTag's, then artag.
std::span<const std::string_view> marker_family_names();

}  // namespace waymark
