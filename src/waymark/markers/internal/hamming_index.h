#pragma once
// Nearest-code search in Hamming space over a fixed list of codes, by multi-index hashing
// (Norouzi, Punjani, Fleet, "Fast Search in Hamming Space with Multi-Index Hashing", CVPR 2012):
// the codes' low bits are cut into m disjoint chunks; a code within r errors of the query has at
// most r / m errors in at least one chunk, so only the entries whose chunk value lies that close
// to the query's are compared. m and the chunk width are chosen for the largest radius asked, to
// touch the fewest entries; where no split beats it (few codes, large radii) queries scan every
// entry instead. CodeLookup (a family's own codes) and ForeignCodes (other families' prints) are
// built on it.

#include <cstdint>
#include <optional>
#include <vector>

namespace waymark::internal {

class HammingIndex {
 public:
  HammingIndex() = default;
  // `codes` use the low `bit_count` bits (1..64); the index is planned for queries of radii up
  // to `planned_radius` (larger radii scan every entry).
  HammingIndex(std::vector<std::uint64_t> codes, int bit_count, int planned_radius);

  struct Nearest {
    std::uint32_t entry = 0;  // index into the codes given
    int distance = 0;
  };
  // The entry nearest to `code` if one lies within `radius` bits; among equally near ones the
  // smallest entry. None for a negative radius.
  std::optional<Nearest> nearest(std::uint64_t code, int radius) const;

  std::size_t size() const { return codes_.size(); }

 private:
  struct Best {
    bool found = false;
    int distance = 0;
    std::uint32_t entry = 0;
  };
  void plan(int bit_count);
  void build();
  void consider(std::uint32_t entry, std::uint64_t code, int radius, Best& best) const;
  // Visits the buckets of `chunk` within `flips_left` bit flips of `value`, flipping bits from
  // `first_bit` on.
  void probe(int chunk, std::uint64_t value, int first_bit, int flips_left, std::uint64_t code,
             int radius, Best& best) const;

  std::vector<std::uint64_t> codes_;
  int planned_radius_ = 0;
  // chunks_ == 0 means scanning. Chunk c covers bits [c * chunk_bits_, (c + 1) * chunk_bits_)
  // from the least significant bit; chunk_entries_[c] lists the entries sorted by that chunk's
  // value, chunk_starts_[c][v] is where value v begins.
  int chunks_ = 0;
  int chunk_bits_ = 0;
  std::vector<std::vector<std::uint32_t>> chunk_starts_;
  std::vector<std::vector<std::uint32_t>> chunk_entries_;
};

}  // namespace waymark::internal
