#include <waymark/markers/code_lookup.h>

#include <string>

#include <waymark/core/error.h>
#include <waymark/markers/internal/hamming_index.h>
#include <waymark/markers/internal/turned_codes.h>

namespace waymark {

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
  index_ = std::make_unique<const internal::HammingIndex>(internal::turned_codes(family),
                                                          family.bit_count(), max_bits_);
}

CodeLookup::~CodeLookup() = default;
CodeLookup::CodeLookup(CodeLookup&&) noexcept = default;
CodeLookup& CodeLookup::operator=(CodeLookup&&) noexcept = default;

std::optional<CodeMatch> CodeLookup::find(std::uint64_t sampled_code) const {
  const int bits = family_->bit_count();
  if (bits < 64 && (sampled_code >> bits) != 0) {
    throw InvalidArgument("sampled code has bits above the " + std::to_string(bits) + " bits of " +
                          std::string(family_->name()));
  }
  // Entries are numbered by (id, rotation), so among equal distances the smaller id wins.
  const std::optional<internal::HammingIndex::Nearest> nearest =
      index_->nearest(sampled_code, max_bits_);
  if (!nearest) return std::nullopt;
  return CodeMatch{static_cast<int>(nearest->entry / 4), static_cast<int>(nearest->entry % 4),
                   nearest->distance};
}

}  // namespace waymark
