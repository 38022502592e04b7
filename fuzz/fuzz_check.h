#pragma once
// A property a fuzzer checks on what a parser or detector returned. A failed check aborts, which
// libFuzzer reports as a crash and saves the input, like a sanitizer's finding.

#include <cstdio>
#include <cstdlib>

namespace waymark::fuzz {

inline void check(bool holds, const char* property) {
  if (holds) return;
  std::fprintf(stderr, "fuzz check failed: %s\n", property);
  std::abort();
}

}  // namespace waymark::fuzz
