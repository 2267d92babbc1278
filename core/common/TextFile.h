#pragma once
// Whole-file text reading and atomic writing.

#include <filesystem>
#include <string>

#include "common/Expected.h"

namespace osteon {

Expected<std::string> readTextFile(const std::filesystem::path& path);
// Writes through a temporary file renamed onto `path` when complete.
Status writeTextFile(const std::string& text, const std::filesystem::path& path);

}  // namespace osteon
