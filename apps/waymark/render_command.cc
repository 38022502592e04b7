// waymark render SCENE -o DIR [--seed N]: renders a scene file (sim/scene_file.h documents its
// schema) into DIR/frame_0000.png ... and DIR/ground_truth.json.

#include <cstdint>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include <waymark/sim/scene_file.h>

#include "commands.h"

namespace waymark::cli {
namespace {

struct RenderOptions {
  std::string scene;
  std::string out_folder;
  std::optional<std::uint64_t> seed;
};

}  // namespace

void add_render_command(CLI::App& app) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* render = app.add_subcommand(
      "render", "Render a synthetic scene file into images and exact ground truth (JSON)");
  render->add_option("scene", options->scene, "Scene file (YAML); see examples/scenes/README.md")
      ->required();
  render
      ->add_option("-o,--out", options->out_folder,
                   "Output folder (created if missing): frame_NNNN.png and ground_truth.json")
      ->required();
  render->add_option("--seed", options->seed,
                     "Noise seed, overriding the scene file's (frame i uses seed + i)");
  render->callback([options] {
    const RenderSummary summary =
        render_scene_file(options->scene, options->out_folder, options->seed);
    std::cout << "rendered " << summary.frames << " frame" << (summary.frames == 1 ? "" : "s")
              << " into " << options->out_folder
              << "; ground truth: " << summary.ground_truth.string() << "\n";
  });
}

}  // namespace waymark::cli
