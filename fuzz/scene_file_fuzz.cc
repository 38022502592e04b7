// Scene files (sim/scene_file.h): the input is the file's YAML text. Parsing must give a scene
// sequence or throw waymark::Error, and so must checking each of its frames, which `waymark
// render` does before drawing any. Nothing is rendered: that takes far longer than parsing, and
// the renderer's input is then a checked scene. A background image path is looked up in an empty
// scratch folder.

#include <cstddef>
#include <cstdint>
#include <string>

#include <waymark/core/error.h>
#include <waymark/sim/scene_file.h>

#include "scratch_folder.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const waymark::fuzz::ScratchFolder folder("scene_file");
  const std::string yaml(reinterpret_cast<const char*>(data), size);
  try {
    const waymark::SceneSequence sequence =
        waymark::parse_scene_yaml(yaml, "fuzz.yaml", folder.path());
    for (int i = 0; i < sequence.frame_count(); ++i) sequence.frame(i).validate();
  } catch (const waymark::Error&) {
  }
  return 0;
}
