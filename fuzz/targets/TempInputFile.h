#pragma once
// For the readers whose entry point is a path (the volume checks run on files
// before ITK or GDCM open them): each input goes to one temporary file, named
// with the extension the reader expects, rewritten for every run.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace osteon::fuzz {

inline std::filesystem::path writeTempInput(const uint8_t* data, size_t size, const std::string& extension) {
  static const std::filesystem::path folder = [] {
    std::filesystem::path f = std::filesystem::temp_directory_path() / ("osteon-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(f);
    return f;
  }();
  const std::filesystem::path path = folder / ("input" + extension);
  std::ofstream(path, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace osteon::fuzz
