// libFuzzer target for the pivot-scene/1 reader. Any text either reads as a scene or is refused
// with an InputError; a scene that was read also saves. Anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "scene/SceneJson.h"

namespace {

// A scene file that is never written, in the repository's scenes/ folder: mesh paths such as
// "assets/meshes/..." resolve (they are looked up, never loaded), and no input file is needed.
const std::string kSceneFile = PIVOT_SOURCE_DIR "/scenes/fuzz-input.json";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const pivot::Scene scene =
        pivot::parseScene(pivot::parseJsonText(text, kSceneFile), kSceneFile);
    (void)pivot::sceneToJson(scene).dump();
  } catch (const pivot::InputError&) {
    // bad input, refused with a message: the expected outcome
  }
  return 0;
}
