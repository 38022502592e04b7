#pragma once
// Every code of a family in its four quarter turns, fast enough for the largest families.

#include <cstdint>
#include <vector>

#include <waymark/markers/family.h>

namespace waymark::internal {

// Entry 4 * id + r is family.rotate(family.code(id), r).
std::vector<std::uint64_t> turned_codes(const MarkerFamily& family);

}  // namespace waymark::internal
