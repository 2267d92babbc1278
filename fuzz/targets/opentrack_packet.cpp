// opentrack "UDP over network" datagrams.
#include <cstddef>
#include <cstdint>

#include "device/TrackerPackets.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  (void)osteon::device::parseOpentrackPacket(data, size);
  return 0;
}
