#include <waymark/detect/internal/blob_segmentation.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace waymark::internal {
namespace {

// A maximal horizontal run of equal pixels in one row, columns x0..x1 inclusive.
struct Run {
  int x0 = 0;
  int x1 = 0;
  int y = 0;
  int parent = 0;  // union-find link to a run of the same component, earlier in raster order
};

// Bit i set where byte i of `word` (its i-th least significant byte) is nonzero.
std::uint64_t nonzero_byte_bits(std::uint64_t word) {
  constexpr std::uint64_t kLow7 = 0x7F7F7F7F7F7F7F7FULL;
  constexpr std::uint64_t kHigh = 0x8080808080808080ULL;
  // High bit of each byte: set iff the byte is nonzero.
  const std::uint64_t high = (((word & kLow7) + kLow7) | word) & kHigh;
  // Gathers the eight high bits (byte i at bit 8i + 7) into bits 56..63, byte i at 56 + i.
  return ((high >> 7) * 0x0102040810204080ULL) >> 56;
}

// Bit i set where pixel i of the `count` (at most 64) from `pixels` is nonzero.
std::uint64_t set_bits(const std::uint8_t* pixels, int count) {
  std::uint64_t bits = 0;
  int k = 0;
  for (; k + 8 <= count; k += 8) {
    std::uint64_t word;
    std::memcpy(&word, pixels + k, sizeof word);
    if constexpr (std::endian::native == std::endian::big) word = __builtin_bswap64(word);
    bits |= nonzero_byte_bits(word) << k;
  }
  for (; k < count; ++k) {
    if (pixels[k] != 0) bits |= std::uint64_t{1} << k;
  }
  return bits;
}

// The same for 64 pixels, the whole of all but a row's last word: with SSE2 in four compares,
// without a loop.
std::uint64_t set_bits_of_64(const std::uint8_t* pixels) {
#if defined(__SSE2__)
  const __m128i zero = _mm_setzero_si128();
  auto unset16 = [&](int k) {
    const __m128i chunk = _mm_loadu_si128(reinterpret_cast<const __m128i*>(pixels + k));
    return static_cast<std::uint64_t>(
        static_cast<unsigned>(_mm_movemask_epi8(_mm_cmpeq_epi8(chunk, zero))));
  };
  return ~(unset16(0) | unset16(16) << 16 | unset16(32) << 32 | unset16(48) << 48);
#else
  return set_bits(pixels, 32) | set_bits(pixels + 32, 32) << 32;
#endif
}

// Appends the runs of set pixels of one row. The row is read 64 pixels at a time as a bit mask,
// and runs are found from its bit transitions: a cluttered row has a run every few pixels, which
// byte-by-byte scanning would pay for in branches.
void set_runs_of_row(const std::uint8_t* row, int width, int y, std::vector<Run>& runs) {
  int run_start = -1;        // first pixel of the run in progress, -1 when outside a run
  std::uint64_t before = 0;  // 1 if the last pixel of the previous 64 is set
  for (int base = 0; base < width; base += 64) {
    const int count = std::min(64, width - base);
    const std::uint64_t bits =
        count == 64 ? set_bits_of_64(row + base) : set_bits(row + base, count);
    // Bit i set where pixel i differs from the one before it: a run starts there, or ended just
    // before it. Pixels past the row's end are unset, so a run reaching the end of a partial last
    // 64 ends there too.
    std::uint64_t changes = bits ^ (bits << 1 | before);
    before = bits >> 63;
    while (changes != 0) {
      const int x = base + std::countr_zero(changes);
      changes &= changes - 1;
      if (run_start < 0) {
        run_start = x;
      } else {
        runs.push_back(Run{run_start, x - 1, y, static_cast<int>(runs.size())});
        run_start = -1;
      }
    }
  }
  if (run_start >= 0) {
    runs.push_back(Run{run_start, width - 1, y, static_cast<int>(runs.size())});
  }
}

int find_root(std::vector<Run>& runs, int i) {
  while (runs[i].parent != i) {
    runs[i].parent = runs[runs[i].parent].parent;  // path halving
    i = runs[i].parent;
  }
  return i;
}

// The root stays the earlier run, so a component's root is its first run in raster order.
void unite(std::vector<Run>& runs, int a, int b) {
  a = find_root(runs, a);
  b = find_root(runs, b);
  if (a < b) {
    runs[b].parent = a;
  } else if (b < a) {
    runs[a].parent = b;
  }
}

// Joins the runs [cur, end) of one row with those [prev, cur) of the row above that touch them:
// columns overlapping, or (slack 1, 8-connectivity) diagonally adjacent.
void join_rows(std::vector<Run>& runs, int prev, int cur, int end, int slack) {
  int i = prev;
  int j = cur;
  while (i < cur && j < end) {
    const Run& a = runs[i];
    const Run& b = runs[j];
    if (a.x1 + slack < b.x0) {
      ++i;
    } else if (b.x1 + slack < a.x0) {
      ++j;
    } else {
      // Most runs touch one run above: the first join only links the new run to its tree.
      if (runs[j].parent == j) {
        runs[j].parent = find_root(runs, i);
      } else {
        unite(runs, i, j);
      }
      // The run ending first can touch nothing further right in the other row.
      if (a.x1 < b.x1) {
        ++i;
      } else {
        ++j;
      }
    }
  }
}

// One blob per union-find tree, in the order of the trees' roots (raster order); `tree_of_run`
// gets each run's blob index. Runs flagged in `outside` (when given) put their blob in
// `touches_border`.
std::vector<Blob> collect(std::vector<Run>& runs, bool is_hole, std::vector<int>& tree_of_run,
                          const std::vector<bool>* outside, std::vector<bool>* touches_border) {
  tree_of_run.resize(runs.size());
  std::vector<Blob> blobs;
  for (int i = 0; i < static_cast<int>(runs.size()); ++i) {
    // Links always point to earlier runs, so a run's link already has its blob index.
    const Run& run = runs[static_cast<std::size_t>(i)];
    const cv::Point left(run.x0, run.y);
    const cv::Point right(run.x1, run.y);
    if (run.parent == i) {
      tree_of_run[static_cast<std::size_t>(i)] = static_cast<int>(blobs.size());
      Blob blob;
      blob.is_hole = is_hole;
      blob.min_x = run.x0;
      blob.max_x = run.x1;
      blob.min_y = run.y;
      blob.max_y = run.y;
      blob.pixel_count = run.x1 - run.x0 + 1;
      blob.extreme_points = {left, right, right, right, left, left};
      blob.trace_start = cv::Point(is_hole ? run.x0 - 1 : run.x0, run.y);
      blobs.push_back(blob);
      if (touches_border)
        touches_border->push_back(outside && (*outside)[static_cast<std::size_t>(i)]);
      continue;
    }
    const int index = tree_of_run[static_cast<std::size_t>(run.parent)];
    tree_of_run[static_cast<std::size_t>(i)] = index;
    Blob& blob = blobs[static_cast<std::size_t>(index)];
    std::array<cv::Point, 6>& extreme = blob.extreme_points;
    // Runs come in raster order: the bottom row so far ends where a run starts a new one.
    if (run.y != blob.max_y) {
      blob.row_span_pixels += extreme[3].x - extreme[4].x + 1;
      blob.max_y = run.y;
      extreme[4] = left;
    }
    extreme[3] = right;
    if (run.y == blob.min_y) extreme[1] = right;
    if (run.x0 < blob.min_x) {
      blob.min_x = run.x0;
      extreme[5] = left;
    }
    if (run.x1 > blob.max_x) {
      blob.max_x = run.x1;
      extreme[2] = right;
    }
    blob.pixel_count += run.x1 - run.x0 + 1;
    if (outside && (*outside)[static_cast<std::size_t>(i)]) {
      (*touches_border)[static_cast<std::size_t>(index)] = true;
    }
  }
  for (Blob& blob : blobs) {
    blob.row_span_pixels += blob.extreme_points[3].x - blob.extreme_points[4].x + 1;
  }
  return blobs;
}

// The labelling's scratch: a frame has tens of thousands of runs, and fresh buffers of that size
// come from the system page by page on every call, which costs more than the labelling itself.
// Kept per thread, so concurrent detect() calls never share one.
struct LabelBuffers {
  std::vector<Run> set_runs;
  std::vector<Run> unset_runs;
  std::vector<bool> unset_outside;
  std::vector<int> set_run_left_of;  // per unset run: the set run ending just left of it, or -1
  std::vector<int> component_of_run;
  std::vector<int> hole_of_run;
};

}  // namespace

BlobSegmentation::BlobSegmentation(const cv::Mat& mask, bool components, bool holes) : mask_(mask) {
  CV_Assert(mask.type() == CV_8UC1);
  if (!components && !holes) return;
  const int width = mask.cols;
  const int height = mask.rows;
  thread_local LabelBuffers buffers;
  std::vector<Run>& set_runs = buffers.set_runs;
  std::vector<Run>& unset_runs = buffers.unset_runs;
  std::vector<bool>& unset_outside = buffers.unset_outside;
  std::vector<int>& set_run_left_of = buffers.set_run_left_of;
  set_runs.clear();
  unset_runs.clear();
  unset_outside.clear();
  set_run_left_of.clear();
  int set_prev = 0;
  int unset_prev = 0;
  for (int y = 0; y < height; ++y) {
    const int set_cur = static_cast<int>(set_runs.size());
    set_runs_of_row(mask.ptr<std::uint8_t>(y), width, y, set_runs);
    const int set_end = static_cast<int>(set_runs.size());
    join_rows(set_runs, set_prev, set_cur, set_end, 1);
    set_prev = set_cur;
    if (!holes) continue;
    // The unset runs are the gaps between the set ones.
    const int unset_cur = static_cast<int>(unset_runs.size());
    int x = 0;
    for (int r = set_cur; r <= set_end; ++r) {
      const int gap_end = r < set_end ? set_runs[static_cast<std::size_t>(r)].x0 - 1 : width - 1;
      if (gap_end >= x) {
        unset_runs.push_back(Run{x, gap_end, y, static_cast<int>(unset_runs.size())});
        unset_outside.push_back(y == 0 || y == height - 1 || x == 0 || gap_end == width - 1);
        set_run_left_of.push_back(x == 0 ? -1 : r - 1);
      }
      if (r < set_end) x = set_runs[static_cast<std::size_t>(r)].x1 + 1;
    }
    join_rows(unset_runs, unset_prev, unset_cur, static_cast<int>(unset_runs.size()), 0);
    unset_prev = unset_cur;
  }
  std::vector<int>& component_of_run = buffers.component_of_run;
  std::vector<Blob> set_blobs = collect(set_runs, false, component_of_run, nullptr, nullptr);
  const int component_count = static_cast<int>(set_blobs.size());
  if (!holes) {
    if (components) {
      blobs_ = std::move(set_blobs);
      std::reverse(blobs_.begin(), blobs_.end());
    }
    return;
  }
  // cv::findContours(RETR_CCOMP) lists the components last found first, each followed by its
  // holes, again last found first; the same order here keeps its candidates' order.
  std::vector<std::vector<Blob>> holes_of(static_cast<std::size_t>(component_count));
  {
    std::vector<int>& hole_of_run = buffers.hole_of_run;
    std::vector<bool> touches_border;
    const std::vector<Blob> hole_blobs =
        collect(unset_runs, true, hole_of_run, &unset_outside, &touches_border);
    for (int r = 0; r < static_cast<int>(unset_runs.size()); ++r) {
      const int hole = hole_of_run[static_cast<std::size_t>(r)];
      // A hole's first run is where its blob was made; its left neighbour is the enclosing
      // component's.
      if (touches_border[static_cast<std::size_t>(hole)] ||
          unset_runs[static_cast<std::size_t>(r)].parent != r) {
        continue;
      }
      const int left = set_run_left_of[static_cast<std::size_t>(r)];
      holes_of[static_cast<std::size_t>(component_of_run[static_cast<std::size_t>(left)])]
          .push_back(hole_blobs[static_cast<std::size_t>(hole)]);
    }
  }
  for (int c = component_count - 1; c >= 0; --c) {
    if (components) blobs_.push_back(set_blobs[static_cast<std::size_t>(c)]);
    const std::vector<Blob>& inside = holes_of[static_cast<std::size_t>(c)];
    blobs_.insert(blobs_.end(), inside.rbegin(), inside.rend());
  }
}

namespace {

// Suzuki & Abe's border following from `first` (see trace_boundary). `Checked`: whether
// neighbours may lie outside the image (and count as unset there); blobs away from the border
// skip that test on every step. A checked border pays for the test only at its pixels on the
// image's edge: elsewhere all eight neighbours are inside (the photos' background blobs reach the
// edge with boundaries of thousands of pixels, whose neighbour tests were a third of the trace).
template <bool Checked>
void follow_border(const cv::Mat& mask, cv::Point first, bool is_hole, std::size_t max_points,
                   std::vector<cv::Point>& boundary) {
  // The 8 neighbours, counter-clockwise on screen from the right.
  static constexpr int kDx[8] = {1, 1, 0, -1, -1, -1, 0, 1};
  static constexpr int kDy[8] = {0, -1, -1, -1, 0, 1, 1, 1};
  const auto stride = static_cast<std::ptrdiff_t>(mask.step[0]);
  const std::ptrdiff_t step[8] = {1,  1 - stride, -stride, -stride - 1,
                                  -1, stride - 1, stride,  stride + 1};
  const auto on_edge = [&](cv::Point at) {
    return Checked && (at.x == 0 || at.y == 0 || at.x == mask.cols - 1 || at.y == mask.rows - 1);
  };
  const auto is_set = [&](const std::uint8_t* pixel, cv::Point at, bool edge, int s) {
    if constexpr (Checked) {
      if (!edge) return pixel[step[s]] != 0;
      const int x = at.x + kDx[s];
      const int y = at.y + kDy[s];
      if (x < 0 || y < 0 || x >= mask.cols || y >= mask.rows) return false;
    }
    return pixel[step[s]] != 0;
  };
  // The unset pixel the border starts from is left of the first pixel of a component, right of
  // the start of a hole's border.
  const std::uint8_t* const first_pixel = mask.ptr<std::uint8_t>(first.y) + first.x;
  const int from = is_hole ? 0 : 4;
  int s = from;
  // The first set neighbour clockwise from there is where the border closes.
  const bool first_on_edge = on_edge(first);
  do {
    s = (s + 7) & 7;
  } while (!is_set(first_pixel, first, first_on_edge, s) && s != from);
  if (s == from) {  // an isolated pixel
    boundary.push_back(first);
    return;
  }
  const std::uint8_t* const last_pixel = first_pixel + step[s];
  const std::uint8_t* here = first_pixel;
  cv::Point point = first;
  for (;;) {
    // The next border pixel is the first set neighbour counter-clockwise after the previous one.
    const bool edge = on_edge(point);
    do {
      s = (s + 1) & 7;
    } while (!is_set(here, point, edge, s));
    boundary.push_back(point);
    const std::uint8_t* const next = here + step[s];
    if ((next == first_pixel && here == last_pixel) || boundary.size() > max_points) return;
    here = next;
    point.x += kDx[s];
    point.y += kDy[s];
    s = (s + 4) & 7;
  }
}

}  // namespace

void BlobSegmentation::trace_boundary(const Blob& blob, std::vector<cv::Point>& boundary,
                                      std::size_t max_points) const {
  boundary.clear();
  // The border's pixels lie within the blob's box (a hole's: one pixel beyond), their neighbours
  // one pixel further.
  const int reach = blob.is_hole ? 2 : 1;
  const bool inside = blob.min_x - reach >= 0 && blob.min_y - reach >= 0 &&
                      blob.max_x + reach < mask_.cols && blob.max_y + reach < mask_.rows;
  if (inside) {
    follow_border<false>(mask_, blob.trace_start, blob.is_hole, max_points, boundary);
  } else {
    follow_border<true>(mask_, blob.trace_start, blob.is_hole, max_points, boundary);
  }
}

}  // namespace waymark::internal
