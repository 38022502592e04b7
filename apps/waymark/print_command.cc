// waymark print --target SPEC -o FILE [--ids LIST] [--page fit|a4|letter] [--dpi N]: writes a
// marker, a sheet of markers, a checkerboard, a ChArUco or a grid board at exact physical size as
// SVG, PDF or PNG (chosen by FILE's extension). The layouts are documented in
// print/marker_sheet.h, print/checkerboard_sheet.h, print/charuco_sheet.h and print/grid_sheet.h,
// the formats in print/vector_page.h.

#include <iostream>
#include <memory>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <waymark/boards/target_spec.h>
#include <waymark/core/error.h>
#include <waymark/core/units.h>
#include <waymark/markers/family.h>
#include <waymark/markers/marker_spec.h>
#include <waymark/print/charuco_sheet.h>
#include <waymark/print/checkerboard_sheet.h>
#include <waymark/print/grid_sheet.h>
#include <waymark/print/marker_sheet.h>
#include <waymark/print/vector_page.h>
#include <waymark/sim/board_file.h>

#include "commands.h"
#include "common_options.h"

namespace waymark::cli {
namespace {

struct PrintOptions {
  std::string target;
  std::string out_file;
  std::string ids;
  std::string page = "fit";
  int dpi = 300;
};

MarkerSheet marker_sheet_for(const MarkerSpec& spec, const PrintOptions& options,
                             const Paper& paper) {
  const std::vector<int> ids =
      options.ids.empty() ? std::vector<int>{spec.id} : parse_id_list(options.ids, *spec.family);
  MarkerSheetOptions sheet_options;
  sheet_options.side_m = spec.side_m;
  sheet_options.paper = paper;
  return marker_sheet(*spec.family, ids, sheet_options);
}

CheckerboardSheet checkerboard_sheet_for(const PrintOptions& options, const Paper& paper) {
  if (!options.ids.empty()) {
    throw InvalidArgument("--ids applies to marker targets, not to '" + options.target + "'");
  }
  return checkerboard_sheet(parse_checkerboard_spec(options.target), paper);
}

void run_print(const PrintOptions& options) {
  const Paper paper = parse_paper(options.page);
  const PageWriteOptions write_options{options.dpi};
  write_options.validate();
  VectorPage page;
  std::string what;
  // Said after the file, as on the labels: which square the size is, and AprilTag's where it
  // differs.
  std::string marker_size;
  if (options.target.starts_with("marker:")) {
    const MarkerSpec spec = parse_marker_spec(options.target);
    const MarkerSheet sheet = marker_sheet_for(spec, options, paper);
    page = sheet.page;
    what =
        std::to_string(sheet.markers.size()) + " marker" + (sheet.markers.size() == 1 ? "" : "s");
    const MarkerFamily& family = *spec.family;
    marker_size =
        std::string(family.name()) + " marker size: " + marker_size_text(family, spec.side_m);
    if (family.border_side_cells() != family.grid_cells()) {
      marker_size += "; waymark's size is the printed square (" +
                     std::to_string(family.grid_cells()) +
                     " cells), AprilTag's its border square (" +
                     std::to_string(family.border_side_cells()) + " cells)";
    }
    marker_size += "\n";
  } else if (options.target.starts_with("checkerboard:")) {
    page = checkerboard_sheet_for(options, paper).page;
    what = "checkerboard";
  } else if (is_board_spec(options.target) || is_yaml_target(options.target)) {
    if (!options.ids.empty()) {
      throw InvalidArgument("--ids applies to marker targets, not to '" + options.target + "'");
    }
    const BoardSpec board = load_board_target(options.target);
    if (const auto* charuco = std::get_if<CharucoBoardSpec>(&board)) {
      page = charuco_sheet(*charuco, paper).page;
      what = "charuco board";
    } else {
      page = grid_sheet(std::get<GridBoardSpec>(board), paper).page;
      what = "grid board";
    }
  } else {
    throw InvalidArgument(
        "target '" + options.target +
        "' is not printable; expected marker:FAMILY:ID:SIDE (e.g. "
        "marker:aruco_4x4_50:0:50mm), checkerboard:COLSxROWS:SQUARE (e.g. "
        "checkerboard:9x6:25mm), charuco:COLSxROWS:SQUARE:MARKER:FAMILY (e.g. "
        "charuco:5x7:40mm:20mm:aruco_6x6_250) or grid:COLSxROWS:MARKER:GAP:FAMILY "
        "(e.g. grid:3x2:50mm:67.5mm:apriltag_36h11)");
  }
  write_vector_page(options.out_file, page, write_options);
  std::cout << "wrote " << options.out_file << " (" << what << ", page "
            << format_length(page.width_m) << " x " << format_length(page.height_m)
            << "); print at 100 % scale, not fit-to-page\n"
            << marker_size;
}

// The convention, then every family name, wrapped to the width of the help text.
std::string print_footer() {
  constexpr std::size_t kLineChars = 96;
  std::string footer = std::string(kMarkerSizeHelp) + "\n" + kLengthHelp + "\nFamilies:";
  std::size_t line_chars = footer.size() - footer.rfind('\n') - 1;
  for (const std::string_view name : marker_family_names()) {
    if (line_chars + 1 + name.size() > kLineChars) {
      footer += "\n ";
      line_chars = 1;
    }
    footer += " ";
    footer += name;
    line_chars += 1 + name.size();
  }
  return footer;
}

}  // namespace

void add_print_command(CLI::App& app) {
  auto options = std::make_shared<PrintOptions>();
  CLI::App* print = app.add_subcommand(
      "print",
      "Write a marker, a sheet of markers, a checkerboard or a board of markers at exact size "
      "(SVG/PDF/PNG)");
  print
      ->add_option("--target", options->target,
                   "marker:FAMILY:ID:SIDE (SIDE the printed square, e.g. 80mm, or border=LENGTH; "
                   "see below), checkerboard:COLSxROWS:SQUARE (inner corners), "
                   "charuco:COLSxROWS:SQUARE:MARKER:FAMILY (squares), "
                   "grid:COLSxROWS:MARKER:GAP:FAMILY (markers) or a board file BOARD.yaml "
                   "(examples/boards/README.md)")
      ->required();
  print
      ->add_option("-o,--out", options->out_file,
                   "Output file; .svg, .pdf or .png picks the format. Replaced only once complete")
      ->required();
  print->add_option("--ids", options->ids,
                    "Markers only: ids to lay out on one sheet instead of the spec's id, e.g. 0-5 "
                    "or 0,3,7-9");
  print
      ->add_option("--page", options->page,
                   "Paper: fit (just big enough), a4 or letter (centred, 10 mm margins)")
      ->capture_default_str();
  print
      ->add_option("--dpi", options->dpi,
                   "PNG resolution in dots per inch, 10-4800 (written into the file)")
      ->check(in_range(10, 4800))
      ->capture_default_str();
  print->footer(print_footer());
  print->callback([options] { run_print(*options); });
}

}  // namespace waymark::cli
