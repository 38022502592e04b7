#include "report.h"

#include "statistics.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace waymark::bench {
namespace {

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) {
    if (!out.empty()) out += " + ";
    out += n;
  }
  return out;
}

const Cell* find_cell(const std::vector<Cell>& cells, const std::string& method) {
  for (const Cell& c : cells) {
    if (c.method == method && c.supported) return &c;
  }
  return nullptr;
}

// The detection of `family` and `id` when the frame holds exactly one, else null.
const Detection* only_detection(const FrameResult& frame, const Detection& like) {
  const Detection* out = nullptr;
  for (const Detection& d : frame.found) {
    if (d.family != like.family || d.id != like.id) continue;
    if (out) return nullptr;
    out = &d;
  }
  return out;
}

void print_photo_markdown(std::ostream& out, const std::vector<Cell>& cells) {
  const Cell& first = cells.front();
  const Cell* reference = find_cell(cells, kPhotoReference);
  out << "### " << first.bucket << ", " << first.resolution << " (" << join(first.families) << ", "
      << first.frames.size() << " photos, no corner truth)\n\n"
      << "| method | markers found (per photo) | false positives | corner distance to "
      << kPhotoReference << ", median px (markers) | ms per frame |\n"
      << "| --- | --- | --- | --- | --- |\n";
  for (const Cell& cell : cells) {
    if (!cell.supported) {
      out << "| " << cell.method << " | n/a (cannot read " << join(cell.families) << ") | | | |\n";
      continue;
    }
    const CellStats s = compute_stats(cell);
    std::string per_photo;
    for (const FrameResult& f : cell.frames) {
      per_photo += (per_photo.empty() ? "" : ", ") + std::to_string(f.score.correct);
    }
    out << "| " << cell.method << " | " << s.correct << " of " << s.markers << " (" << per_photo
        << ") | " << s.false_positives << " | ";
    if (reference && reference != &cell) {
      const std::vector<double> d = corner_distances(cell, *reference);
      out << fixed(median(d), 3) << " (" << d.size() / 4 << ")";
    } else {
      out << "-";
    }
    out << " | " << fixed(s.ms_median, 2) << " |";
    if (s.errors > 0) out << " " << s.errors << " calls threw: " << cell.first_error;
    out << "\n";
  }
  out << "\n";
}

}  // namespace

std::vector<double> corner_distances(const Cell& cell, const Cell& reference) {
  std::vector<double> distances;
  const std::size_t frames = std::min(cell.frames.size(), reference.frames.size());
  for (std::size_t i = 0; i < frames; ++i) {
    for (const Detection& d : cell.frames[i].found) {
      const Detection* mine = only_detection(cell.frames[i], d);
      const Detection* theirs = only_detection(reference.frames[i], d);
      if (!mine || !theirs) continue;
      for (int k = 0; k < 4; ++k) {
        distances.push_back((mine->corners_px[k] - theirs->corners_px[k]).norm());
      }
    }
  }
  return distances;
}

CellStats compute_stats(const Cell& cell) {
  CellStats stats;
  std::vector<double> errors;
  std::vector<double> ms;
  double squared_sum = 0;
  for (const FrameResult& f : cell.frames) {
    ++stats.frames;
    stats.markers += f.score.markers;
    stats.correct += f.score.correct;
    stats.false_positives += f.score.false_positives;
    stats.mean_offset_px += f.score.offset_sum_px;
    for (double e : f.score.corner_errors_px) {
      errors.push_back(e);
      squared_sum += e * e;
    }
    if (!f.error) ms.push_back(f.ms);
  }
  stats.errors = cell.errors;
  stats.detection_rate =
      stats.markers > 0 ? static_cast<double>(stats.correct) / stats.markers : std::nan("");
  stats.corner_rmse_px = errors.empty() ? std::nan("") : std::sqrt(squared_sum / errors.size());
  stats.corner_median_px = median(errors);
  if (!errors.empty()) stats.mean_offset_px /= static_cast<double>(errors.size());
  stats.ms_median = median(ms);
  return stats;
}

std::optional<std::pair<double, std::string>> speed_ratio(const std::vector<Cell>& cells,
                                                          const std::string& method) {
  double own = std::nan("");
  double fastest = std::numeric_limits<double>::infinity();
  std::string peer;
  for (const Cell& c : cells) {
    if (!c.supported) continue;
    const double ms = compute_stats(c).ms_median;
    if (c.method == method) own = ms;
    if (std::find(kDefaultPeers.begin(), kDefaultPeers.end(), c.method) != kDefaultPeers.end() &&
        ms < fastest) {
      fastest = ms;
      peer = c.method;
    }
  }
  if (std::isnan(own) || peer.empty()) return std::nullopt;
  return std::pair{fastest / own, peer};
}

void print_markdown(std::ostream& out, const std::vector<Cell>& cells,
                    const std::string& ratio_method) {
  if (cells.empty()) return;
  const Cell& first = cells.front();
  if (!first.corner_truth) {
    print_photo_markdown(out, cells);
    return;
  }
  out << "### " << first.bucket << ", " << first.resolution << " (" << join(first.families) << ", "
      << first.frames.size() << " frames)\n\n"
      << "| method | detected | false positives | corner RMSE px | corner median px | "
         "mean offset px | ms per frame |\n"
      << "| --- | --- | --- | --- | --- | --- | --- |\n";
  for (const Cell& cell : cells) {
    if (!cell.supported) {
      out << "| " << cell.method << " | n/a (cannot read " << join(cell.families)
          << ") | | | | | |\n";
      continue;
    }
    const CellStats s = compute_stats(cell);
    out << "| " << cell.method;
    if (cell.families_read.size() < cell.families.size()) {
      out << " (" << join(cell.families_read) << " only)";
    }
    out << " | ";
    if (s.markers == 0) {
      out << "-";
    } else {
      out << fixed(100.0 * s.detection_rate, 1) << "% (" << s.correct << "/" << s.markers << ")";
    }
    out << " | " << s.false_positives << " | " << fixed(s.corner_rmse_px, 3) << " | "
        << fixed(s.corner_median_px, 3) << " | ";
    if (s.correct > 0) {
      out << "(" << fixed(s.mean_offset_px.x(), 2) << ", " << fixed(s.mean_offset_px.y(), 2) << ")";
    } else {
      out << "-";
    }
    out << " | " << fixed(s.ms_median, 2) << " |";
    if (s.errors > 0) out << " " << s.errors << " calls threw: " << cell.first_error;
    out << "\n";
  }
  if (const auto r = speed_ratio(cells, ratio_method)) {
    out << "\n"
        << ratio_method << " speed: " << fixed(r->first, 2) << "x the faster peer default ("
        << r->second << ")\n";
  }
  out << "\n";
}

nlohmann::json cells_to_json(const std::vector<Cell>& cells, const std::string& ratio_method) {
  // NaN is not JSON: statistics over nothing are written as null.
  const auto number = [](double v) { return std::isnan(v) ? nlohmann::json() : nlohmann::json(v); };
  nlohmann::json out = nlohmann::json::array();
  const auto ratio = speed_ratio(cells, ratio_method);
  for (const Cell& cell : cells) {
    nlohmann::json j;
    j["method"] = cell.method;
    j["bucket"] = cell.bucket;
    j["resolution"] = cell.resolution;
    j["families"] = cell.families;
    j["families_read"] = cell.families_read;
    j["supported"] = cell.supported;
    j["errors"] = cell.errors;
    if (cell.errors > 0) j["first_error"] = cell.first_error;
    if (cell.supported) {
      const CellStats s = compute_stats(cell);
      j["markers"] = s.markers;
      j["correct"] = s.correct;
      j["detection_rate"] = number(s.detection_rate);
      j["false_positives"] = s.false_positives;
      j["corner_rmse_px"] = number(s.corner_rmse_px);
      j["corner_median_px"] = number(s.corner_median_px);
      j["mean_offset_px"] = {s.mean_offset_px.x(), s.mean_offset_px.y()};
      j["ms_median"] = number(s.ms_median);
      j["corner_truth"] = cell.corner_truth;
      if (!cell.corner_truth) {
        const Cell* reference = find_cell(cells, kPhotoReference);
        if (reference && reference != &cell) {
          const std::vector<double> d = corner_distances(cell, *reference);
          j["reference"] = kPhotoReference;
          j["markers_compared"] = d.size() / 4;
          j["corner_median_to_reference_px"] = number(median(d));
        }
      }
      nlohmann::json frames = nlohmann::json::array();
      for (const FrameResult& f : cell.frames) {
        frames.push_back({{"source", f.source},
                          {"markers", f.score.markers},
                          {"correct", f.score.correct},
                          {"false_positives", f.score.false_positives},
                          {"detections", f.detections},
                          {"ms", f.ms},
                          {"error", f.error}});
      }
      j["frames"] = std::move(frames);
    }
    if (ratio && cell.method == ratio_method) {
      j["speed_ratio_vs_faster_default_peer"] = {{"ratio", ratio->first}, {"peer", ratio->second}};
    }
    out.push_back(std::move(j));
  }
  return out;
}

}  // namespace waymark::bench
