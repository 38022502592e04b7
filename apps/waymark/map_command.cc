// waymark map build --camera FILE (--family F --side S | --markers marker:FAMILY:SIDE ...)
//                   --anchor [FAMILY:]ID -o map.yml IMAGES...
// A marker map from overlapping photos of markers whose positions are unknown
// (maps/map_builder.h): the map file on disk, the report on stdout (--json: as JSON), progress
// and the unreadable images on stderr.

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <waymark/calib/view_detection.h>
#include <waymark/core/error.h>
#include <waymark/core/image_view.h>
#include <waymark/detect/marker_detector.h>
#include <waymark/io/camera_file.h>
#include <waymark/io/frame_source.h>
#include <waymark/maps/map_builder.h>
#include <waymark/maps/marker_map_file.h>
#include <waymark/markers/family.h>
#include <waymark/markers/marker_spec.h>

#include "commands.h"
#include "common_options.h"
#include "map_build_markers.h"
#include "map_build_report.h"

namespace waymark::cli {
namespace {

struct MapBuildArgs {
  std::string camera_file;
  std::string family;
  std::string side;
  std::vector<std::string> markers;
  std::string anchor;
  std::string output;
  std::vector<std::string> inputs;
  bool json = false;
  bool full_precision = false;
  double moved_px = MapBuildOptions{}.moved_rms_px;
};

// Every frame's markers of the families; unreadable frames are named on stderr and counted.
std::vector<MapBuildView> detect_views(const std::vector<std::string>& inputs, const Camera& camera,
                                       const std::vector<MarkerFamilySpec>& families,
                                       int* unreadable) {
  for (const std::string& input : inputs) {
    if (names_camera(input)) {
      throw InvalidArgument(input +
                            ": map build takes photos (image files, folders or videos), "
                            "not a live camera");
    }
  }
  MarkerDetectorOptions detector_options;
  detector_options.families.clear();  // not the default family
  for (const MarkerFamilySpec& f : families)
    detector_options.families.push_back(std::string(f.family->name()));
  const MarkerDetector detector(detector_options);
  const std::unique_ptr<FrameSource> source = open_frame_source(inputs, {});
  std::vector<MapBuildView> views;
  while (std::optional<Frame> frame = source->next()) {
    if (!frame->error.empty()) {
      std::cerr << "could not read " << frame->source << ": " << frame->error << "\n";
      ++*unreadable;
      continue;
    }
    check_frame_size(camera, *frame);
    views.push_back({frame->source, detector.detect(view_of(frame->gray))});
  }
  return views;
}

void run_map_build(const MapBuildArgs& args) {
  const std::vector<MarkerFamilySpec> families =
      map_build_families(args.family, args.side, args.markers);
  const MapAnchor anchor = map_build_anchor(args.anchor, families);
  const Camera camera = load_camera(args.camera_file);
  MapBuildOptions options;
  options.anchor_family = anchor.family;
  options.anchor_id = anchor.id;
  // Only the families given are detected, so every marker seen has its family's side.
  options.side_m = [families](const MarkerFamily& family, int) {
    for (const MarkerFamilySpec& f : families) {
      if (f.family == &family) return f.side_m;
    }
    return 0.0;  // refused by build_marker_map, naming the marker
  };
  options.moved_rms_px = args.moved_px;
  options.validate();  // before the images are read: a bad --anchor is known at once
  int unreadable = 0;
  const std::vector<MapBuildView> views = detect_views(args.inputs, camera, families, &unreadable);
  const MarkerMapBuild build = build_marker_map(camera, views, options);
  save_marker_map(build.map, args.output);
  if (args.json) {
    std::cout << as_written(map_build_json(build), args.full_precision).dump(2) << "\n";
  } else {
    write_map_build_report(std::cout, build);
  }
  std::cerr << "wrote " << args.output << " (" << build.map.markers().size() << " markers)\n";
  if (unreadable > 0) throw UnreadableFrames(unreadable);
}

void add_build_command(CLI::App& map) {
  auto args = std::make_shared<MapBuildArgs>();
  CLI::App* cmd = map.add_subcommand(
      "build", "Build a marker map from overlapping photos of markers by bundle adjustment");
  add_camera_option(*cmd, args->camera_file);
  cmd->add_option("--family", args->family,
                  "the markers' family, e.g. apriltag_36h11, when there is one (with --side)");
  cmd->add_option("--side", args->side,
                  "every marker's printed side, e.g. 120mm (or border=LENGTH, see below)");
  cmd->add_option("--markers", args->markers,
                  "instead of --family/--side: a family and its printed side as "
                  "marker:FAMILY:SIDE, e.g. marker:apriltag_36h11:120mm; repeat it for each "
                  "family (each family once)")
      // One spec per --markers, so that the photos after it stay inputs.
      ->allow_extra_args(false);
  cmd->add_option("--anchor", args->anchor,
                  "the marker whose frame is the map frame (it must be in the photos): its id, "
                  "or FAMILY:ID when several families are mapped")
      ->required();
  cmd->add_option("-o,--output", args->output,
                  "map file to write (YAML, examples/maps/README.md); a failed build leaves a "
                  "file already there as it was")
      ->required();
  // Not add_inputs_option: a live camera (camera:N) gives no set of photos to adjust.
  cmd->add_option("inputs", args->inputs, "image files, folders or video files")->required();
  cmd->add_flag("--json", args->json, "print the report as JSON instead of text");
  add_full_precision_flag(*cmd, args->full_precision);
  cmd->add_option("--moved-px", args->moved_px,
                  "a marker whose corners miss by more than this RMS in some photo, after the "
                  "adjustment, moved between photos and is left out of the map (pixels; raise it "
                  "for blurred or compressed photos)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->callback([args] { run_map_build(*args); });
  cmd->footer(std::string("Markers of several families, each printed at its own size:\n"
                          "  --markers marker:apriltag_36h11:120mm --markers "
                          "marker:aruco_6x6_250:80mm\n"
                          "  --anchor apriltag_36h11:0\n\n") +
              "Photos should overlap: every marker in at least 2 photos, each photo\n"
              "with several markers. Markers that no chain of photos links to the\n"
              "anchor, and markers moved between photos, are named and left out;\n"
              "markers seen once or poorly constrained are named in the report.\n" +
              kMarkerSizeHelp + "\n" + kLengthHelp + "\n" + kExitCodesHelp + "\n");
}

}  // namespace

void add_map_command(CLI::App& app) {
  CLI::App* map = app.add_subcommand("map", "Marker maps: build one from photos");
  map->require_subcommand(1);
  add_build_command(*map);
}

}  // namespace waymark::cli
