// Bone placement files (.scene.json).
#include <cstddef>
#include <cstdint>
#include <string>

#include "formats/PlacementsFile.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  (void)osteon::formats::parsePlacements(std::string(reinterpret_cast<const char*>(data), size), "fuzz");
  return 0;
}
