#include <waymark/markers/internal/hamming_index.h>

#include <algorithm>
#include <bit>

#include <waymark/core/simd_clones.h>

namespace waymark::internal {
namespace {

// Chunk values index a table of 2^bits starts (4 bytes each): 16 bits cap it at 256 KiB per chunk.
constexpr int kMaxChunkBits = 16;

// Values within `radius` bits of a `bits`-bit value: sum of binomial(bits, i), i <= radius.
double ball_size(int bits, int radius) {
  double total = 0;
  double term = 1;
  for (int i = 0; i <= radius; ++i) {
    total += term;
    term = term * (bits - i) / (i + 1);
  }
  return total;
}

// Every entry compared: for few codes, and for radii beyond the plan.
WAYMARK_POPCOUNT_CLONES void scan(const std::uint64_t* codes, std::uint32_t count,
                                  std::uint64_t code, int radius, bool& found, int& best_distance,
                                  std::uint32_t& best_entry) {
  for (std::uint32_t e = 0; e < count; ++e) {
    const int distance = __builtin_popcountll(code ^ codes[e]);
    if (distance <= radius && (!found || distance < best_distance)) {
      found = true;
      best_distance = distance;
      best_entry = e;
    }
  }
}

}  // namespace

HammingIndex::HammingIndex(std::vector<std::uint64_t> codes, int bit_count, int planned_radius)
    : codes_(std::move(codes)), planned_radius_(std::max(0, planned_radius)) {
  plan(bit_count);
  build();
}

void HammingIndex::plan(int bit_count) {
  // Cost in memory touches per query: a scan reads every entry; m chunks of w bits with radius r
  // probe m * ball(w, r) buckets holding entries / 2^w entries each.
  const double entries = static_cast<double>(codes_.size());
  const int useful_bits = static_cast<int>(std::bit_width(codes_.size())) + 1;
  double best_cost = entries;
  chunks_ = 0;
  for (int m = 1; m <= planned_radius_ + 1; ++m) {
    const int w = std::min({kMaxChunkBits, bit_count / m, useful_bits});
    if (w < 1) break;
    const int r = planned_radius_ / m;
    const double cost = m * ball_size(w, r) * (1.0 + entries / static_cast<double>(1u << w));
    if (cost < best_cost) {
      best_cost = cost;
      chunks_ = m;
      chunk_bits_ = w;
    }
  }
}

void HammingIndex::build() {
  const std::uint64_t mask = (std::uint64_t{1} << chunk_bits_) - 1;
  const std::size_t values = std::size_t{1} << chunk_bits_;
  chunk_starts_.resize(static_cast<std::size_t>(chunks_));
  chunk_entries_.resize(static_cast<std::size_t>(chunks_));
  for (int c = 0; c < chunks_; ++c) {
    // Counting sort of the entries by this chunk's value.
    std::vector<std::uint32_t>& starts = chunk_starts_[static_cast<std::size_t>(c)];
    starts.assign(values + 1, 0);
    const auto value_of = [&](std::uint64_t code) { return (code >> (c * chunk_bits_)) & mask; };
    for (const std::uint64_t code : codes_) ++starts[value_of(code) + 1];
    for (std::size_t v = 0; v < values; ++v) starts[v + 1] += starts[v];
    std::vector<std::uint32_t> next(starts.begin(), starts.end() - 1);
    std::vector<std::uint32_t>& sorted = chunk_entries_[static_cast<std::size_t>(c)];
    sorted.resize(codes_.size());
    for (std::uint32_t e = 0; e < codes_.size(); ++e) sorted[next[value_of(codes_[e])]++] = e;
  }
}

void HammingIndex::consider(std::uint32_t entry, std::uint64_t code, int radius, Best& best) const {
  const int distance = std::popcount(code ^ codes_[entry]);
  if (distance <= radius && (!best.found || distance < best.distance ||
                             (distance == best.distance && entry < best.entry))) {
    best = Best{true, distance, entry};
  }
}

void HammingIndex::probe(int chunk, std::uint64_t value, int first_bit, int flips_left,
                         std::uint64_t code, int radius, Best& best) const {
  const std::vector<std::uint32_t>& starts = chunk_starts_[static_cast<std::size_t>(chunk)];
  const std::vector<std::uint32_t>& sorted = chunk_entries_[static_cast<std::size_t>(chunk)];
  for (std::uint32_t i = starts[value]; i < starts[value + 1]; ++i) {
    consider(sorted[i], code, radius, best);
  }
  if (flips_left == 0) return;
  // Each value within the radius is reached once: flips go to increasing bit positions.
  for (int b = first_bit; b < chunk_bits_; ++b) {
    probe(chunk, value ^ (std::uint64_t{1} << b), b + 1, flips_left - 1, code, radius, best);
  }
}

std::optional<HammingIndex::Nearest> HammingIndex::nearest(std::uint64_t code, int radius) const {
  if (radius < 0) return std::nullopt;
  Best best;
  if (chunks_ == 0 || radius > planned_radius_) {
    scan(codes_.data(), static_cast<std::uint32_t>(codes_.size()), code, radius, best.found,
         best.distance, best.entry);
  } else {
    // If every chunk had more than radius / chunks_ errors, there would be more than radius.
    const std::uint64_t mask = (std::uint64_t{1} << chunk_bits_) - 1;
    for (int c = 0; c < chunks_; ++c) {
      probe(c, (code >> (c * chunk_bits_)) & mask, 0, radius / chunks_, code, radius, best);
    }
  }
  if (!best.found) return std::nullopt;
  return Nearest{best.entry, best.distance};
}

}  // namespace waymark::internal
