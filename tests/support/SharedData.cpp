#include "support/SharedData.h"

#include <cstdlib>
#include <system_error>

namespace osteon::test {

std::optional<std::filesystem::path> realCtFolder() {
  std::filesystem::path root = OSTEON_SHARED_DATA_DIR;
  if (const char* env = std::getenv("OSTEON_SHARED_DATA"); env && *env) root = env;
  const std::filesystem::path folder = root / "ct-abdomen-pancreas-512x512x134";
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) return std::nullopt;
  return folder;
}

}  // namespace osteon::test
