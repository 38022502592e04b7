#pragma once
// A fuzzer's input read as a few header bytes that choose sizes and options, then the rest as
// the payload (pixels, text). Reading past the end gives zeros, so every input is usable and a
// short one explores the smallest choices.

#include <cstddef>
#include <cstdint>
#include <span>

namespace waymark::fuzz {

class FuzzInput {
 public:
  FuzzInput(const std::uint8_t* data, std::size_t size) : bytes_(data, size) {}

  // The next header byte, 0 once the input is used up.
  std::uint8_t byte() { return position_ < bytes_.size() ? bytes_[position_++] : 0; }
  // A whole number in [low, high] (a span of at most 256) from the next byte.
  int in_range(int low, int high) { return low + byte() % (high - low + 1); }

  // The bytes after the header bytes taken so far.
  std::span<const std::uint8_t> rest() const { return bytes_.subspan(position_); }

 private:
  std::span<const std::uint8_t> bytes_;
  std::size_t position_ = 0;
};

}  // namespace waymark::fuzz
