// Scene scripts (config/scenes/*.scene.yaml): YAML, every step's keys and values, then
// the checks against a knee's bones and placements.
#include <cstddef>
#include <cstdint>
#include <string>

#include "formats/SceneScript.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  auto script =
      osteon::formats::parseSceneScript(std::string(reinterpret_cast<const char*>(data), size), "fuzz.scene.yaml");
  if (script)
    (void)osteon::formats::checkSceneScript(*script, {"femur", "tibia", "fibula", "patella"}, {"segmented", "truth"});
  return 0;
}
