#include "report.h"

#include "statistics.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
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

// The median times of `a` and of `b` over the frames both ran on without an error.
std::pair<double, double> common_medians(const Cell& a, const Cell& b) {
  std::map<int, double> a_ms;
  for (const FrameResult& f : a.frames) {
    if (!f.error) a_ms[f.frame] = f.ms;
  }
  std::vector<double> a_common;
  std::vector<double> b_common;
  for (const FrameResult& f : b.frames) {
    const auto it = a_ms.find(f.frame);
    if (f.error || it == a_ms.end()) continue;
    a_common.push_back(it->second);
    b_common.push_back(f.ms);
  }
  return {median(a_common), median(b_common)};
}

// The line under a table that has markers no method or only some methods searched: how many
// detections each such method put on them.
void print_unsearched(std::ostream& out, const std::vector<Cell>& cells) {
  std::string line;
  for (const Cell& cell : cells) {
    if (!cell.supported) continue;
    const CellStats s = compute_stats(cell);
    if (s.unsearched_markers == 0) continue;
    line += (line.empty() ? "" : ", ") + cell.method + " " +
            std::to_string(s.false_positives_on_unsearched) + " (of " +
            std::to_string(s.unsearched_markers) + ")";
  }
  if (line.empty()) return;
  out << "\nfalse positives centred on markers of families the method did not search (of how "
         "many such markers were in view): "
      << line << "\n";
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

// The line under a table: `ratio_method`'s speed against the faster peer default.
void print_speed_line(std::ostream& out, const std::vector<Cell>& cells,
                      const std::string& ratio_method) {
  if (const auto r = speed_ratio(cells, ratio_method)) {
    out << "\n"
        << ratio_method << " speed: " << fixed(r->first, 2) << "x the faster peer default ("
        << r->second << ")\n";
  }
}

void print_photo_markdown(std::ostream& out, const std::vector<Cell>& cells,
                          const std::string& ratio_method) {
  const Cell& first = cells.front();
  const Cell* reference = find_cell(cells, kPhotoReference);
  out << "### " << first.bucket << ", " << first.resolution << " (" << join(first.families) << ", "
      << first.bucket_frames << " photos, no corner truth)\n\n";
  if (!first.note.empty()) out << first.note << "\n\n";
  out << "| method | markers found (per photo) | false positives | corner distance to "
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
  print_speed_line(out, cells, ratio_method);
  out << "\n";
}

}  // namespace

std::vector<double> corner_distances(const Cell& cell, const Cell& reference) {
  // By frame index: a method may have run on only some of the bucket's frames.
  std::map<int, const FrameResult*> theirs_by_frame;
  for (const FrameResult& f : reference.frames) theirs_by_frame[f.frame] = &f;
  std::vector<double> distances;
  for (const FrameResult& f : cell.frames) {
    const auto it = theirs_by_frame.find(f.frame);
    if (it == theirs_by_frame.end()) continue;
    for (const Detection& d : f.found) {
      const Detection* mine = only_detection(f, d);
      const Detection* theirs = only_detection(*it->second, d);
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
    stats.unsearched_markers += f.score.unsearched_markers;
    stats.false_positives_on_unsearched += f.score.false_positives_on_unsearched;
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
  const auto own = std::find_if(cells.begin(), cells.end(),
                                [&](const Cell& c) { return c.method == method && c.supported; });
  if (own == cells.end()) return std::nullopt;
  double ratio_to_faster = std::numeric_limits<double>::infinity();
  std::string peer;
  for (const Cell& c : cells) {
    if (!c.supported ||
        std::find(kDefaultPeers.begin(), kDefaultPeers.end(), c.method) == kDefaultPeers.end()) {
      continue;
    }
    const auto [own_ms, peer_ms] = common_medians(*own, c);
    const double ratio = peer_ms / own_ms;
    if (!std::isnan(ratio) && ratio < ratio_to_faster) {
      ratio_to_faster = ratio;
      peer = c.method;
    }
  }
  if (peer.empty()) return std::nullopt;
  return std::pair{ratio_to_faster, peer};
}

void print_markdown(std::ostream& out, const std::vector<Cell>& cells,
                    const std::string& ratio_method) {
  if (cells.empty()) return;
  const Cell& first = cells.front();
  if (!first.corner_truth) {
    print_photo_markdown(out, cells, ratio_method);
    return;
  }
  out << "### " << first.bucket << ", " << first.resolution << " (" << join(first.families) << ", "
      << first.bucket_frames << " frames)\n\n";
  if (!first.note.empty()) out << first.note << "\n\n";
  out << "| method | detected | false positives | corner RMSE px | corner median px | "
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
      out << " (" << join(cell.families_read) << " only";
      if (static_cast<int>(cell.frames.size()) < cell.bucket_frames) {
        out << ", " << cell.frames.size() << " frames";
      }
      out << ")";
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
  print_unsearched(out, cells);
  print_speed_line(out, cells, ratio_method);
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
    j["bucket_frames"] = cell.bucket_frames;
    if (!cell.note.empty()) j["note"] = cell.note;
    j["supported"] = cell.supported;
    j["errors"] = cell.errors;
    if (cell.errors > 0) j["first_error"] = cell.first_error;
    if (cell.supported) {
      const CellStats s = compute_stats(cell);
      j["markers"] = s.markers;
      j["correct"] = s.correct;
      j["detection_rate"] = number(s.detection_rate);
      j["false_positives"] = s.false_positives;
      j["unsearched_markers"] = s.unsearched_markers;
      j["false_positives_on_unsearched_markers"] = s.false_positives_on_unsearched;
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
        frames.push_back(
            {{"frame", f.frame},
             {"source", f.source},
             {"markers", f.score.markers},
             {"correct", f.score.correct},
             {"false_positives", f.score.false_positives},
             {"false_positives_on_unsearched_markers", f.score.false_positives_on_unsearched},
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
