#pragma once
// Turns the per-frame results into the numbers we quote: a markdown table per board set and
// resolution, waymark's speed ratio against the fastest peer, and a JSON document with the
// summary and every frame.

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "method.h"
#include "runner.h"

namespace waymark::bench {

struct CellStats {
  int boards = 0;      // frames with a board
  int correct = 0;     // found with every corner within the tolerance
  int wrong = 0;       // found, but some corner off (or the order is not a lattice order)
  int boards_8px = 0;  // frames whose board has squares of at least 8 px
  int correct_8px = 0;
  int printed_order = 0;       // correct detections that came out in the printed order
  double error_median_px = 0;  // over every corner of the correct detections
  double error_rms_px = 0;
  double error_max_px = 0;
  Eigen::Vector2d mean_offset_px = Eigen::Vector2d::Zero();  // mean (detected - truth)
  double ms_board_median = 0;  // median over the frames with a board of each frame's time
  double ms_empty_median = 0;  // the same over the frames without a board
  int empty = 0;               // frames without a board
  int false_boards = 0;        // of those, frames where the method returned a board
};

CellStats compute_stats(const Cell& cell);

// How many times faster a method is than one peer on the frames where both return the correct
// board: the median over those frames of each frame's ratio (peer ms / method ms). Unlike the
// ratio of the medians over all frames with a board, it is not flattered by a peer's slow
// failures.
struct PairedRatio {
  std::string peer;
  int frames = 0;           // frames that both found correctly
  double median_ratio = 0;  // > 1: the method is faster
};

// How many times faster `method` is than the fastest other supported method of the same set,
// with and without a board (> 1: faster), and per peer on the frames both find. nullopt when the
// method or no peer ran.
struct SpeedRatio {
  std::string fastest_peer_board;
  double ratio_board = 0;
  std::string fastest_peer_empty;
  double ratio_empty = 0;
  // One per peer that found at least one board correctly where the method did too, in the
  // order of the cells.
  std::vector<PairedRatio> paired;
  // The entry of paired with the smallest median: the speed-up over the peer that comes closest
  // on the frames both find. nullopt when no peer shares a correct frame.
  std::optional<PairedRatio> closest_paired;
};
std::optional<SpeedRatio> speed_ratio(const std::vector<Cell>& cells, const std::string& method);

// One markdown table for the cells of one grid and resolution (as run_methods returns them),
// followed by `ratio_method`'s speed ratio line.
void print_markdown(std::ostream& out, const std::vector<Cell>& cells,
                    const std::string& ratio_method);

nlohmann::json cells_to_json(const std::vector<Cell>& cells, const std::string& ratio_method);

}  // namespace waymark::bench
