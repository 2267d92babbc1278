// 3D Slicer Markups seed files (.mrk.json).
#include <cstddef>
#include <cstdint>
#include <string>

#include "formats/MarkupsJson.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  (void)osteon::formats::parseSeeds(std::string(reinterpret_cast<const char*>(data), size), "fuzz");
  return 0;
}
