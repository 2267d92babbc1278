// Display configs (config/displays/*.yaml): YAML, then every check of the set-up.
#include <cstddef>
#include <cstdint>
#include <string>

#include "formats/DisplayConfigFile.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  (void)osteon::formats::parseDisplayConfig(std::string(reinterpret_cast<const char*>(data), size), "fuzz.yaml",
                                            "/nonexistent");
  return 0;
}
