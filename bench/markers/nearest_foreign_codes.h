#pragma once
// The codes of another family that a detector searching one family could most easily take for
// its own: for the foreign_families bucket, whose foreign markers must never be reported. (The
// library's markers/foreign_codes.h is another thing: the decoder's table of other families'
// prints, which it uses to refuse them.)

#include <vector>

#include <waymark/markers/family.h>

namespace waymark::bench {

struct NearestForeignCode {
  int id = 0;    // id in the foreign family
  int bits = 0;  // bits from the nearest code of the searched family, in any of its 4 turns
};

// The `count` codes of `foreign` nearest to a code of `searched` (ties by id), nearest first:
// each foreign marker's printed cells read as `searched` would read them (its bit cells sampled on
// the foreign marker's printed grid), against every searched code in each of its four turns.
// Both families must have the same printed grid and border (apriltag_36h11 and the 6x6 ArUco
// families, aruco_mip_36h12, apriltag_36h10, artag: 8 cells, a black border one cell wide);
// throws InvalidArgument otherwise.
std::vector<NearestForeignCode> nearest_foreign_codes(const MarkerFamily& foreign,
                                                      const MarkerFamily& searched, int count);

}  // namespace waymark::bench
