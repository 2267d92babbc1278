// Studio scripts and session files (--script, --session): both JSON readers.
#include <cstddef>
#include <cstdint>
#include <string>

#include "formats/StudioScript.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  (void)osteon::formats::parseStudioScript(text, "fuzz.json");
  (void)osteon::formats::parseStudioSession(text, "fuzz.json");
  return 0;
}
