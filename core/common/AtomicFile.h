#pragma once
// Writing an output file so that it either appears whole or not at all.

#include <filesystem>

#include "common/Expected.h"

namespace osteon {

// A temporary path beside `target` with the same compound extension (so format
// writers that dispatch on the extension still work). commit() renames it onto the
// target; if the object is destroyed without commit(), the temporary is removed.
class AtomicOutput {
 public:
  explicit AtomicOutput(std::filesystem::path target);
  ~AtomicOutput();
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  const std::filesystem::path& tempPath() const { return temp_; }
  const std::filesystem::path& target() const { return target_; }
  Status commit();

 private:
  std::filesystem::path target_;
  std::filesystem::path temp_;
  bool committed_ = false;
};

// Checks that `target`'s folder exists (creating it if needed) and can take a file.
Status prepareOutputFolder(const std::filesystem::path& target);

}  // namespace osteon
