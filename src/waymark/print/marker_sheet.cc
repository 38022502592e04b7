#include <waymark/print/marker_sheet.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <set>
#include <string>

#include <waymark/core/error.h>
#include <waymark/core/units.h>
#include <waymark/markers/marker_geometry.h>
#include <waymark/print/board_page.h>

namespace waymark {
namespace {

std::string label_of(const MarkerFamily& family, int id, double side_m) {
  return std::string(family.name()) + " id " + std::to_string(id) + ", " +
         marker_size_text(family, side_m);
}

std::string id_range_of(const MarkerFamily& family) {
  return std::string(family.name()) + " has " + std::to_string(family.code_count()) + " ids (0.." +
         std::to_string(family.code_count() - 1) + ")";
}

void check_id(const MarkerFamily& family, int id) {
  if (!family.has_id(id)) {
    throw InvalidArgument("marker id " + std::to_string(id) + " is out of range; " +
                          id_range_of(family));
  }
}

// The size of one marker's slot and where its parts sit inside it (see the header's layout).
struct Slot {
  double width_m = 0;
  double height_m = 0;
  double square_left_m = 0;  // the printed square's top-left corner, from the slot's
  double square_top_m = 0;
  double label_left_m = 0;
  double label_baseline_m = 0;
};

Slot slot_for(double side_m, double quiet_m, double label_width_m) {
  const double framed_m = side_m + 2 * quiet_m;
  Slot slot;
  slot.width_m = std::max(framed_m, label_width_m);
  slot.height_m = framed_m + kLabelBandM;
  slot.square_left_m = 0.5 * (slot.width_m - framed_m) + quiet_m;
  slot.square_top_m = quiet_m;
  // The label starts under the square's left edge when it fits from there, else at the slot's.
  slot.label_left_m = label_width_m <= slot.width_m - slot.square_left_m ? slot.square_left_m : 0.0;
  slot.label_baseline_m = framed_m + kLabelBaselineM;
  return slot;
}

struct Grid {
  int cols = 0;
  PagePlacement placement;
};

int rows_for(int count, int cols) { return (count + cols - 1) / cols; }

Grid choose_grid(const Paper& paper, int count, const Slot& slot) {
  if (paper.is_fit()) {
    const int cols = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(count))));
    const int rows = rows_for(count, cols);
    return Grid{cols, *try_place_on_paper(paper, Orientation::kPortrait, cols * slot.width_m,
                                          rows * slot.height_m)};
  }
  for (const Orientation orientation : {Orientation::kPortrait, Orientation::kLandscape}) {
    for (int cols = count; cols >= 1; --cols) {
      const int rows = rows_for(count, cols);
      if (const std::optional<PagePlacement> placed =
              try_place_on_paper(paper, orientation, cols * slot.width_m, rows * slot.height_m)) {
        return Grid{cols, *placed};
      }
    }
  }
  // Nothing fits: say whether one marker is too big or only the number of them.
  place_on_paper(paper, slot.width_m, slot.height_m, "one marker with its quiet zone and label");
  int most = 0;
  for (const Orientation orientation : {Orientation::kPortrait, Orientation::kLandscape}) {
    int cols = 1;
    while (try_place_on_paper(paper, orientation, (cols + 1) * slot.width_m, slot.height_m)) ++cols;
    int rows = 1;
    while (try_place_on_paper(paper, orientation, slot.width_m, (rows + 1) * slot.height_m)) ++rows;
    most = std::max(most, cols * rows);
  }
  throw InvalidArgument(std::to_string(count) + " markers do not fit one " + paper.name +
                        " page, which holds " + std::to_string(most) +
                        " of this size; print fewer ids per page or use --page fit");
}

int parse_whole(std::string_view text, std::string_view list) {
  int value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() || value < 0) {
    throw InvalidArgument("ids '" + std::string(list) + "': '" + std::string(text) +
                          "' is not a whole number; write ids and ranges like 0-5 or 0,3,7-9");
  }
  return value;
}

}  // namespace

void MarkerSheetOptions::validate() const {
  if (!(side_m > 0) || !std::isfinite(side_m)) {
    throw InvalidArgument("marker side must be positive (the printed square's side, e.g. 50mm)");
  }
  if (!(quiet_zone_cells >= 0) || !std::isfinite(quiet_zone_cells)) {
    throw InvalidArgument("quiet zone must be zero or more cells");
  }
}

MarkerSheet marker_sheet(const MarkerFamily& family, std::span<const int> ids,
                         const MarkerSheetOptions& options) {
  options.validate();
  if (ids.empty()) throw InvalidArgument("a marker sheet needs at least one id");
  for (const int id : ids) check_id(family, id);
  const int cells = family.grid_cells();
  const double cell_m = options.side_m / cells;
  const double quiet_m = options.quiet_zone_cells * cell_m;
  double label_width_m = 0;
  for (const int id : ids) {
    label_width_m =
        std::max(label_width_m,
                 estimated_text_width_m(label_of(family, id, options.side_m), kLabelFontSizeM));
  }
  const Slot slot = slot_for(options.side_m, quiet_m, label_width_m);
  const int count = static_cast<int>(ids.size());
  const Grid grid = choose_grid(options.paper, count, slot);

  MarkerSheet sheet;
  sheet.page.width_m = grid.placement.page_width_m;
  sheet.page.height_m = grid.placement.page_height_m;
  for (int i = 0; i < count; ++i) {
    const int id = ids[static_cast<std::size_t>(i)];
    const double slot_left = grid.placement.content_left_m + (i % grid.cols) * slot.width_m;
    const double slot_top = grid.placement.content_top_m + (i / grid.cols) * slot.height_m;
    const PlacedMarker placed{id, slot_left + slot.square_left_m, slot_top + slot.square_top_m};
    add_marker_cells(sheet.page, family, id, placed.left_m, placed.top_m, options.side_m);
    sheet.page.labels.push_back(PageText{label_of(family, id, options.side_m),
                                         slot_left + slot.label_left_m,
                                         slot_top + slot.label_baseline_m, kLabelFontSizeM});
    sheet.markers.push_back(placed);
  }
  return sheet;
}

std::string marker_size_text(const MarkerFamily& family, double side_m) {
  const double border_m = border_side_m(family, side_m);  // also checks side_m
  if (family.border_side_cells() == family.grid_cells()) return format_length(side_m);
  return format_length(side_m) + " (AprilTag size " + format_length(border_m) + ")";
}

std::vector<int> parse_id_list(std::string_view text, const MarkerFamily& family) {
  const auto bad = [&](const std::string& why) {
    return InvalidArgument("ids '" + std::string(text) + "': " + why +
                           "; write ids and ranges like 0-5 or 0,3,7-9");
  };
  if (text.empty()) throw bad("the list is empty");
  std::vector<int> ids;
  std::set<int> seen;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string_view item = text.substr(start, comma - start);
    if (item.empty()) throw bad("an item is empty");
    const std::size_t dash = item.find('-', 1);
    const int first = parse_whole(item.substr(0, dash), text);
    const int last =
        dash == std::string_view::npos ? first : parse_whole(item.substr(dash + 1), text);
    if (last < first) {
      throw bad("range " + std::string(item) + " runs backwards (write " + std::to_string(last) +
                "-" + std::to_string(first) + ")");
    }
    // Checked before expanding, so a typo such as 0-99999999 fails at once.
    for (const int bound : {first, last}) {
      if (!family.has_id(bound)) {
        throw InvalidArgument("ids '" + std::string(text) + "': id " + std::to_string(bound) +
                              " is out of range; " + id_range_of(family));
      }
    }
    for (int id = first; id <= last; ++id) {
      if (!seen.insert(id).second) throw bad("id " + std::to_string(id) + " is listed twice");
      ids.push_back(id);
    }
    start = comma + 1;
  }
  return ids;
}

}  // namespace waymark
