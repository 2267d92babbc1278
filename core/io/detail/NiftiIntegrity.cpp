#include "detail/PayloadChecks.h"

#include <cstdint>
#include <cstring>
#include <system_error>
#include <vector>

#include <zlib.h>

#include "common/Text.h"

namespace osteon::io {
namespace {

template <class T>
T readField(const unsigned char* header, size_t offset, bool swap) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, header + offset, sizeof(T));
  if (swap)
    for (size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(b[i], b[sizeof(T) - 1 - i]);
  T v;
  std::memcpy(&v, b, sizeof(T));
  return v;
}

// Bytes the header says the file must hold: the voxel offset plus the voxel data.
// Returns a negative value when the header is not NIfTI-1 or NIfTI-2.
double requiredBytes(const unsigned char* h, size_t available) {
  if (available < 348) return -1;
  const int32_t size_le = readField<int32_t>(h, 0, false);
  const int32_t size_swapped = readField<int32_t>(h, 0, true);
  const bool swap = size_le != 348 && size_le != 540;
  const int32_t header_size = swap ? size_swapped : size_le;
  double voxels = 1, offset = 0, bits = 0;
  if (header_size == 348) {
    const int16_t dims = readField<int16_t>(h, 40, swap);
    if (dims < 1 || dims > 7) return -1;
    for (int d = 1; d <= dims; ++d) voxels *= std::max<int16_t>(readField<int16_t>(h, 40 + 2 * d, swap), 1);
    bits = readField<int16_t>(h, 72, swap);
    offset = readField<float>(h, 108, swap);
  } else if (header_size == 540 && available >= 540) {
    const int64_t dims = readField<int64_t>(h, 16, swap);
    if (dims < 1 || dims > 7) return -1;
    for (int d = 1; d <= dims; ++d) voxels *= std::max<int64_t>(readField<int64_t>(h, 16 + 8 * d, swap), 1);
    bits = readField<int16_t>(h, 14, swap);
    offset = static_cast<double>(readField<int64_t>(h, 168, swap));
  } else {
    return -1;
  }
  return std::max(offset, double(header_size)) + voxels * bits / 8.0;
}

}  // namespace

Status checkNiftiFile(const std::filesystem::path& path) {
  const std::string name = path.string();
  gzFile file = gzopen(name.c_str(), "rb");  // reads uncompressed files as they are
  if (!file) return badInput(name + ": cannot open for reading");
  std::vector<unsigned char> buffer(1 << 20);
  const int first = gzread(file, buffer.data(), static_cast<unsigned>(buffer.size()));
  const double required = first > 0 ? requiredBytes(buffer.data(), static_cast<size_t>(first)) : -1;
  double total = first > 0 ? first : 0;
  const bool compressed = gzdirect(file) == 0;
  if (compressed) {
    // Inflating to the end is what verifies the stream and its CRC.
    int n = first;
    while (n > 0) {
      n = gzread(file, buffer.data(), static_cast<unsigned>(buffer.size()));
      if (n > 0) total += n;
    }
  } else {
    std::error_code ec;
    total = static_cast<double>(std::filesystem::file_size(path, ec));
  }
  int code = Z_OK;
  const std::string why = gzerror(file, &code);
  const bool stream_error = code != Z_OK && code != Z_STREAM_END;
  const int closed = gzclose_r(file);
  if (compressed && (stream_error || closed != Z_OK))
    return badInput(name + ": truncated or corrupt gzip data" + (why.empty() ? std::string() : " (" + why + ")"));
  if (required < 0) return badInput(name + ": not a NIfTI-1 or NIfTI-2 file (bad header)");
  if (total < required)
    return badInput(name + ": truncated: holds " + countText(total) + " bytes where its header needs " +
                    countText(required));
  return {};
}

}  // namespace osteon::io
