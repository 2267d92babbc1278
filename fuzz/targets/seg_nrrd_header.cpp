// What Osteon itself reads of a .seg.nrrd: the header's key/value pairs (one
// "key:=value" per line, as NRRD stores them) into a label table, and 3D
// Slicer's colour tables (.ctbl).
#include <cstddef>
#include <cstdint>
#include <string>

#include "detail/SlicerSegmentation.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  osteon::io::MetaData header;
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    const size_t separator = line.find(":=");
    if (separator != std::string::npos) header[line.substr(0, separator)] = line.substr(separator + 2);
    start = end + 1;
  }
  (void)osteon::io::labelTableFromMetaData(header, "fuzz.seg.nrrd");
  (void)osteon::io::parseColorTable(text, "fuzz.ctbl");
  return 0;
}
