#include <waymark/markers/code_lookup.h>

#include <algorithm>
#include <bit>
#include <string>

#include <waymark/core/error.h>

namespace waymark {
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

// Every code rotated through the four turns: entry 4 * id + r.
std::vector<std::uint64_t> turned_codes(const MarkerFamily& family) {
  // A turn permutes bits, so it distributes over OR: turning each byte of a code through a table
  // of 256 turned byte values is a few lookups instead of one step per bit, which keeps building
  // the 262140 entries of apriltag_circle49h12 fast.
  const int bytes = (family.bit_count() + 7) / 8;
  std::vector<std::uint64_t> turned_bytes(static_cast<std::size_t>(3 * bytes * 256));
  const auto slot = [&](int r, int b, std::uint64_t v) {
    return static_cast<std::size_t>(((r - 1) * bytes + b) * 256) + static_cast<std::size_t>(v);
  };
  for (int r = 1; r < 4; ++r) {
    for (int b = 0; b < bytes; ++b) {
      // rotate() reads only the family's bits, so the top byte's spare bits do not matter.
      for (std::uint64_t v = 0; v < 256; ++v)
        turned_bytes[slot(r, b, v)] = family.rotate(v << (8 * b), r);
    }
  }
  std::vector<std::uint64_t> turned;
  turned.reserve(family.codes().size() * 4);
  for (const std::uint64_t code : family.codes()) {
    turned.push_back(code);
    for (int r = 1; r < 4; ++r) {
      std::uint64_t rotated = 0;
      for (int b = 0; b < bytes; ++b) rotated |= turned_bytes[slot(r, b, (code >> (8 * b)) & 0xff)];
      turned.push_back(rotated);
    }
  }
  return turned;
}

}  // namespace

CodeLookup::CodeLookup(const MarkerFamily& family, int max_bits)
    : family_(&family),
      max_bits_(max_bits == kCorrectable ? family.max_correctable_bits() : max_bits) {
  if (max_bits_ < 0 || max_bits_ > family.max_correctable_bits()) {
    throw InvalidArgument(
        "code lookup for " + std::string(family.name()) + ": max_bits " + std::to_string(max_bits) +
        " is out of range; it must lie in 0.." + std::to_string(family.max_correctable_bits()) +
        " (the family's (min_hamming - 1) / 2 with min_hamming " +
        std::to_string(family.min_hamming()) + "), beyond which a code can be nearer a wrong id");
  }
  entry_codes_ = turned_codes(family);
  plan_index();
  build_index();
}

void CodeLookup::plan_index() {
  // Cost in memory touches per query: a scan reads every entry; m chunks of w bits with radius r
  // probe m * ball(w, r) buckets holding entries / 2^w entries each.
  const double entries = static_cast<double>(entry_codes_.size());
  const int useful_bits = static_cast<int>(std::bit_width(entry_codes_.size())) + 1;
  double best_cost = entries;
  chunks_ = 0;
  for (int m = 1; m <= max_bits_ + 1; ++m) {
    const int w = std::min({kMaxChunkBits, family_->bit_count() / m, useful_bits});
    if (w < 1) break;
    // If every chunk had more than r = max_bits / m errors, there would be m * (r + 1) > max_bits.
    const int r = max_bits_ / m;
    const double cost = m * ball_size(w, r) * (1.0 + entries / static_cast<double>(1u << w));
    if (cost < best_cost) {
      best_cost = cost;
      chunks_ = m;
      chunk_bits_ = w;
      chunk_radius_ = r;
    }
  }
}

void CodeLookup::build_index() {
  const std::uint64_t mask = (std::uint64_t{1} << chunk_bits_) - 1;
  const std::size_t values = std::size_t{1} << chunk_bits_;
  chunk_starts_.resize(static_cast<std::size_t>(chunks_));
  chunk_entries_.resize(static_cast<std::size_t>(chunks_));
  for (int c = 0; c < chunks_; ++c) {
    // Counting sort of the entries by this chunk's value.
    std::vector<std::uint32_t>& starts = chunk_starts_[static_cast<std::size_t>(c)];
    starts.assign(values + 1, 0);
    const auto value_of = [&](std::uint64_t code) { return (code >> (c * chunk_bits_)) & mask; };
    for (const std::uint64_t code : entry_codes_) ++starts[value_of(code) + 1];
    for (std::size_t v = 0; v < values; ++v) starts[v + 1] += starts[v];
    std::vector<std::uint32_t> next(starts.begin(), starts.end() - 1);
    std::vector<std::uint32_t>& sorted = chunk_entries_[static_cast<std::size_t>(c)];
    sorted.resize(entry_codes_.size());
    for (std::uint32_t e = 0; e < entry_codes_.size(); ++e) {
      sorted[next[value_of(entry_codes_[e])]++] = e;
    }
  }
}

void CodeLookup::consider(std::uint32_t entry, std::uint64_t sampled_code, Best& best) const {
  const int distance = std::popcount(sampled_code ^ entry_codes_[entry]);
  // Entries are numbered by (id, rotation), so among equal distances the smaller entry wins.
  if (distance <= max_bits_ && (!best.found || distance < best.distance ||
                                (distance == best.distance && entry < best.entry))) {
    best = Best{true, distance, entry};
  }
}

void CodeLookup::probe(int chunk, std::uint64_t value, int first_bit, int flips_left,
                       std::uint64_t sampled_code, Best& best) const {
  const std::vector<std::uint32_t>& starts = chunk_starts_[static_cast<std::size_t>(chunk)];
  const std::vector<std::uint32_t>& sorted = chunk_entries_[static_cast<std::size_t>(chunk)];
  for (std::uint32_t i = starts[value]; i < starts[value + 1]; ++i) {
    consider(sorted[i], sampled_code, best);
  }
  if (flips_left == 0) return;
  // Each value within the radius is reached once: flips go to increasing bit positions.
  for (int b = first_bit; b < chunk_bits_; ++b) {
    probe(chunk, value ^ (std::uint64_t{1} << b), b + 1, flips_left - 1, sampled_code, best);
  }
}

std::optional<CodeMatch> CodeLookup::find(std::uint64_t sampled_code) const {
  const int bits = family_->bit_count();
  if (bits < 64 && (sampled_code >> bits) != 0) {
    throw InvalidArgument("sampled code has bits above the " + std::to_string(bits) + " bits of " +
                          std::string(family_->name()));
  }
  Best best;
  if (chunks_ == 0) {
    for (std::uint32_t e = 0; e < entry_codes_.size(); ++e) consider(e, sampled_code, best);
  } else {
    const std::uint64_t mask = (std::uint64_t{1} << chunk_bits_) - 1;
    for (int c = 0; c < chunks_; ++c) {
      probe(c, (sampled_code >> (c * chunk_bits_)) & mask, 0, chunk_radius_, sampled_code, best);
    }
  }
  if (!best.found) return std::nullopt;
  return CodeMatch{static_cast<int>(best.entry / 4), static_cast<int>(best.entry % 4),
                   best.distance};
}

}  // namespace waymark
