// Tracker timelines (.timeline.json).
#include <cstddef>
#include <cstdint>
#include <string>

#include "formats/TimelineFile.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  (void)osteon::formats::parseTimeline(std::string(reinterpret_cast<const char*>(data), size), "fuzz");
  return 0;
}
