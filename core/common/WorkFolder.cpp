#include "common/WorkFolder.h"

#include <fcntl.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>

namespace osteon {
namespace {

// FNV-1a of the path made absolute, 8 hex digits.
std::string pathHash(const std::filesystem::path& path) {
  std::error_code ec;
  const std::filesystem::path absolute = std::filesystem::absolute(path, ec);
  uint32_t h = 2166136261u;
  for (unsigned char ch : (ec ? path : absolute).lexically_normal().string()) h = (h ^ ch) * 16777619u;
  char hex[9];
  std::snprintf(hex, sizeof hex, "%08x", h);
  return hex;
}

}  // namespace

Status makeWritableFolder(const std::filesystem::path& folder) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) return badInput(kCannotBeMade + ec.message());
  if (!folderWritable(folder)) return badInput("cannot be written");
  return {};
}

bool folderWritable(const std::filesystem::path& folder) {
  const std::filesystem::path probe = folder / (".osteon-write-probe-" + std::to_string(::getpid()));
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  if (fd < 0) return false;
  ::close(fd);
  ::unlink(probe.c_str());
  return true;
}

std::filesystem::path userDataFolder() {
  if (const char* xdg = std::getenv("XDG_DATA_HOME"); xdg && *xdg == '/') return std::filesystem::path(xdg) / "osteon";
  const char* home = std::getenv("HOME");
  return std::filesystem::path(home && *home ? home : "/tmp") / ".local" / "share" / "osteon";
}

Expected<WorkFolder> chooseWorkFolder(const std::filesystem::path& beside, const std::string& name,
                                      const std::filesystem::path& out_dir, const std::string& what) {
  if (!out_dir.empty()) {
    if (Status s = makeWritableFolder(out_dir); !s)
      return badInput("--out " + out_dir.string() + ": " + s.error().message);
    return WorkFolder{out_dir, ""};
  }
  const std::filesystem::path here = beside.empty() ? std::filesystem::path(".") : beside;
  if (folderWritable(here)) return WorkFolder{beside, ""};
  const std::filesystem::path mine = userDataFolder() / (name + "-" + pathHash(here / name));
  if (Status s = makeWritableFolder(mine); !s)
    return badInput(here.string() + " is read-only, and the user data folder " + mine.string() + ": " +
                    s.error().message + ": give a folder with --out DIR");
  return WorkFolder{mine, here.string() + " is read-only: " + what + " saved in " + mine.string()};
}

}  // namespace osteon
