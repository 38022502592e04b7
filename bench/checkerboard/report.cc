#include "report.h"

#include "statistics.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace waymark::bench {
namespace {

std::string rate(int hits, int total) {
  if (total == 0) return "-";
  return fixed(100.0 * hits / total, 1) + "% (" + std::to_string(hits) + "/" +
         std::to_string(total) + ")";
}

std::string grid_name(const CheckerboardGrid& grid) {
  return std::to_string(grid.cols) + "x" + std::to_string(grid.rows);
}

}  // namespace

CellStats compute_stats(const Cell& cell) {
  CellStats stats;
  std::vector<double> errors;
  std::vector<double> ms_board;
  std::vector<double> ms_empty;
  double squared_sum = 0;
  for (const FrameResult& f : cell.frames) {
    if (!f.has_board) {
      ++stats.empty;
      stats.false_boards += f.found ? 1 : 0;
      ms_empty.push_back(f.ms);
      continue;
    }
    ++stats.boards;
    ms_board.push_back(f.ms);
    const bool big = f.min_square_px >= 8.0;
    stats.boards_8px += big ? 1 : 0;
    if (!f.found) continue;
    if (!f.score.correct) {
      ++stats.wrong;
      continue;
    }
    ++stats.correct;
    stats.correct_8px += big ? 1 : 0;
    stats.printed_order += f.score.printed_order ? 1 : 0;
    stats.mean_offset_px += f.score.mean_offset_px;
    for (double e : f.score.errors_px) {
      errors.push_back(e);
      squared_sum += e * e;
      stats.error_max_px = std::max(stats.error_max_px, e);
    }
  }
  if (stats.correct > 0) stats.mean_offset_px /= stats.correct;
  stats.error_median_px = median(errors);
  stats.error_rms_px = errors.empty() ? std::nan("") : std::sqrt(squared_sum / errors.size());
  if (errors.empty()) stats.error_max_px = std::nan("");
  stats.ms_board_median = median(ms_board);
  stats.ms_empty_median = median(ms_empty);
  return stats;
}

namespace {

// The median of peer ms / own ms over the board frames both found correctly (the cells of one
// run hold the same frames in the same order); nullopt when there are none.
std::optional<PairedRatio> paired_ratio(const Cell& own, const Cell& peer) {
  std::vector<double> ratios;
  for (std::size_t i = 0; i < own.frames.size() && i < peer.frames.size(); ++i) {
    const FrameResult& a = own.frames[i];
    const FrameResult& b = peer.frames[i];
    if (!a.has_board || !a.found || !a.score.correct || !b.found || !b.score.correct) continue;
    ratios.push_back(b.ms / a.ms);
  }
  if (ratios.empty()) return std::nullopt;
  return PairedRatio{peer.method, static_cast<int>(ratios.size()), median(ratios)};
}

}  // namespace

std::optional<SpeedRatio> speed_ratio(const std::vector<Cell>& cells, const std::string& method) {
  const auto own = std::find_if(cells.begin(), cells.end(),
                                [&](const Cell& c) { return c.method == method && c.supported; });
  if (own == cells.end()) return std::nullopt;
  const CellStats own_stats = compute_stats(*own);
  SpeedRatio ratio;
  double best_board = std::numeric_limits<double>::infinity();
  double best_empty = std::numeric_limits<double>::infinity();
  for (const Cell& c : cells) {
    if (c.method == method || !c.supported) continue;
    const CellStats s = compute_stats(c);
    if (s.ms_board_median < best_board) {
      best_board = s.ms_board_median;
      ratio.fastest_peer_board = c.method;
    }
    if (s.ms_empty_median < best_empty) {
      best_empty = s.ms_empty_median;
      ratio.fastest_peer_empty = c.method;
    }
    if (const std::optional<PairedRatio> paired = paired_ratio(*own, c)) {
      ratio.paired.push_back(*paired);
    }
  }
  if (ratio.fastest_peer_board.empty()) return std::nullopt;
  ratio.ratio_board = best_board / own_stats.ms_board_median;
  ratio.ratio_empty = best_empty / own_stats.ms_empty_median;
  for (const PairedRatio& p : ratio.paired) {
    if (!ratio.closest_paired || p.median_ratio < ratio.closest_paired->median_ratio) {
      ratio.closest_paired = p;
    }
  }
  return ratio;
}

void print_markdown(std::ostream& out, const std::vector<Cell>& cells,
                    const std::string& ratio_method) {
  if (cells.empty()) return;
  out << "### " << grid_name(cells.front().grid) << " inner corners, " << cells.front().resolution
      << "\n\n"
      << "| method | found | found, squares >= 8 px | wrong | corner err median px | "
         "corner err RMS px | corner err max px | in printed order | ms with board | ms without "
         "board | false boards "
         "|\n"
      << "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const Cell& cell : cells) {
    if (!cell.supported) {
      out << "| " << cell.method << " | n/a (cannot look for this grid) | | | | | | | | | |\n";
      continue;
    }
    const CellStats s = compute_stats(cell);
    out << "| " << cell.method << " | " << rate(s.correct, s.boards) << " | "
        << rate(s.correct_8px, s.boards_8px) << " | " << s.wrong << " | "
        << fixed(s.error_median_px, 3) << " | " << fixed(s.error_rms_px, 3) << " | "
        << fixed(s.error_max_px, 2) << " | " << s.printed_order << "/" << s.correct << " | "
        << fixed(s.ms_board_median, 2) << " | " << fixed(s.ms_empty_median, 2) << " | "
        << s.false_boards << "/" << s.empty << " |\n";
  }
  if (const std::optional<SpeedRatio> r = speed_ratio(cells, ratio_method)) {
    out << "\n"
        << ratio_method << " speed: " << fixed(r->ratio_board, 1)
        << "x the fastest peer with a board (" << r->fastest_peer_board << "), "
        << fixed(r->ratio_empty, 1) << "x without a board (" << r->fastest_peer_empty << "); ";
    if (const std::optional<PairedRatio>& closest = r->closest_paired) {
      out << "paired, on the frames both find: " << fixed(closest->median_ratio, 1)
          << "x the peer closest in speed (" << closest->peer << ", median over " << closest->frames
          << " frames)\n";
    } else {
      out << "paired: no frame where a peer and " << ratio_method << " both found the board\n";
    }
  }
  out << "\n";
}

nlohmann::json cells_to_json(const std::vector<Cell>& cells, const std::string& ratio_method) {
  // NaN is not JSON: statistics over nothing are written as null.
  const auto number = [](double v) { return std::isnan(v) ? nlohmann::json() : nlohmann::json(v); };
  nlohmann::json out = nlohmann::json::array();
  for (const Cell& cell : cells) {
    nlohmann::json j;
    j["method"] = cell.method;
    j["resolution"] = cell.resolution;
    j["grid"] = grid_name(cell.grid);
    j["supported"] = cell.supported;
    if (cell.supported) {
      const CellStats s = compute_stats(cell);
      j["boards"] = s.boards;
      j["correct"] = s.correct;
      j["wrong"] = s.wrong;
      j["detection_rate"] = s.boards > 0 ? nlohmann::json(double(s.correct) / s.boards) : nullptr;
      j["boards_squares_ge_8px"] = s.boards_8px;
      j["correct_squares_ge_8px"] = s.correct_8px;
      j["detection_rate_squares_ge_8px"] =
          s.boards_8px > 0 ? nlohmann::json(double(s.correct_8px) / s.boards_8px) : nullptr;
      j["printed_order"] = s.printed_order;
      j["corner_error_median_px"] = number(s.error_median_px);
      j["corner_error_rms_px"] = number(s.error_rms_px);
      j["corner_error_max_px"] = number(s.error_max_px);
      j["mean_offset_px"] = {s.mean_offset_px.x(), s.mean_offset_px.y()};
      j["ms_with_board_median"] = number(s.ms_board_median);
      j["ms_without_board_median"] = number(s.ms_empty_median);
      j["frames_without_board"] = s.empty;
      j["false_boards"] = s.false_boards;
      nlohmann::json frames = nlohmann::json::array();
      for (const FrameResult& f : cell.frames) {
        nlohmann::json fj{
            {"source", f.source}, {"has_board", f.has_board}, {"found", f.found}, {"ms", f.ms}};
        if (f.has_board) {
          fj["min_square_px"] = f.min_square_px;
          if (f.found) {
            fj["correct"] = f.score.correct;
            double worst = 0;
            for (double e : f.score.errors_px) worst = std::max(worst, e);
            fj["max_corner_error_px"] = worst;
          }
        }
        frames.push_back(std::move(fj));
      }
      j["frames"] = std::move(frames);
    }
    out.push_back(std::move(j));
  }
  if (const std::optional<SpeedRatio> r = speed_ratio(cells, ratio_method)) {
    for (nlohmann::json& j : out) {
      if (j["method"] != ratio_method) continue;
      j["speed_ratio_vs_fastest_peer"] = {{"with_board", r->ratio_board},
                                          {"with_board_peer", r->fastest_peer_board},
                                          {"without_board", r->ratio_empty},
                                          {"without_board_peer", r->fastest_peer_empty}};
      nlohmann::json paired = nlohmann::json::object();
      for (const PairedRatio& p : r->paired) {
        paired[p.peer] = {{"frames", p.frames}, {"median_ratio", p.median_ratio}};
      }
      const std::optional<PairedRatio>& closest = r->closest_paired;
      j["speed_ratio_paired"] = {
          {"per_peer", std::move(paired)},
          {"smallest_median_ratio", closest ? nlohmann::json(closest->median_ratio) : nullptr},
          {"smallest_median_ratio_peer", closest ? nlohmann::json(closest->peer) : nullptr}};
    }
  }
  return out;
}

}  // namespace waymark::bench
