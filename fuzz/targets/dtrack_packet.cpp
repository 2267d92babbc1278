// ART DTrack2 ASCII datagrams, as the network tracker receives them.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "device/TrackerPackets.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  (void)osteon::device::parseDTrackPacket(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
