#pragma once
// A random generator seeded from the running test's name, so a test's randomness does not depend
// on which tests ran before it (docs/ARCHITECTURE.md, "How the code is written").

#include <cstdint>
#include <random>
#include <string>

#include <gtest/gtest.h>

namespace waymark::testing {

inline std::mt19937_64 test_rng() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string name = std::string(info->test_suite_name()) + "." + info->name();
  std::uint64_t hash = 14695981039346656037ull;  // FNV-1a
  for (const char c : name) hash = (hash ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  return std::mt19937_64(hash);
}

}  // namespace waymark::testing
