#pragma once
// A fresh folder under the system temp directory, removed with everything in it.

#include <filesystem>
#include <string>
#include <vector>

namespace osteon::test {

class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

// Writes `bytes` to `path` verbatim.
void writeBytes(const std::filesystem::path& path, const std::string& bytes);
std::string readBytes(const std::filesystem::path& path);
// Files in `folder` (names only), sorted.
std::vector<std::string> listFolder(const std::filesystem::path& folder);

}  // namespace osteon::test
