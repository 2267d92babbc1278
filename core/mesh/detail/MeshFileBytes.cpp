#include "detail/MeshFileBytes.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

#include "common/AtomicFile.h"

namespace osteon::mesh::detail {

std::optional<double> number(std::string_view word) {
  if (word.empty() || word.size() > 64) return std::nullopt;
  const std::string copy(word);
  char* end = nullptr;
  const double v = std::strtod(copy.c_str(), &end);
  if (end != copy.c_str() + copy.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<long long> integer(std::string_view word) {
  if (word.empty() || word.size() > 20) return std::nullopt;
  const std::string copy(word);
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(copy.c_str(), &end, 10);
  if (end != copy.c_str() + copy.size() || errno == ERANGE) return std::nullopt;
  return v;
}

bool startsWithWord(std::string_view bytes, std::string_view word) {
  size_t i = 0;
  while (i < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[i]))) ++i;
  return bytes.substr(i, word.size()) == word;
}

uint32_t littleEndian32(const unsigned char* p) {
  return static_cast<uint32_t>(p[0]) | static_cast<uint32_t>(p[1]) << 8 | static_cast<uint32_t>(p[2]) << 16 |
         static_cast<uint32_t>(p[3]) << 24;
}

float littleEndianFloat(const unsigned char* p) {
  const uint32_t bits = littleEndian32(p);
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

Status writeFileAtomically(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write) {
  const auto failed = [&] { return internalError(path.string() + ": could not write (" + std::strerror(errno) + ")"); };
  if (Status s = prepareOutputFolder(path); !s) return s;
  AtomicOutput output(path);
  {
    std::ofstream out(output.tempPath(), std::ios::binary);
    if (!out) return failed();
    write(out);
    out.flush();
    if (!out) return failed();
  }
  return output.commit();
}

}  // namespace osteon::mesh::detail
