#include "support/SharedData.h"

#include <cstdlib>
#include <system_error>

namespace osteon::test {

namespace {

std::optional<std::filesystem::path> sharedFolder(const char* name) {
  std::filesystem::path root = OSTEON_SHARED_DATA_DIR;
  if (const char* env = std::getenv("OSTEON_SHARED_DATA"); env && *env) root = env;
  const std::filesystem::path folder = root / name;
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) return std::nullopt;
  return folder;
}

}  // namespace

std::optional<std::filesystem::path> realCtFolder() { return sharedFolder("ct-abdomen-pancreas-512x512x134"); }

std::optional<std::filesystem::path> referenceLabelsFolder() { return sharedFolder("ct-abdomen-3mm-reference-labels"); }

std::optional<std::filesystem::path> mandiblePopulationFolder() { return sharedFolder("ct-head-neck-mandible-30"); }

std::optional<std::filesystem::path> labelledVertebraFolder() { return sharedFolder("ct-vertebra-dicom-3slices"); }

}  // namespace osteon::test
