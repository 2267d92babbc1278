#include "common/AtomicFile.h"

#include <unistd.h>
#include <atomic>
#include <string>
#include <system_error>

#include "common/Text.h"

namespace osteon {
namespace {

std::atomic<unsigned> temp_counter{0};

std::filesystem::path makeTempPath(const std::filesystem::path& target) {
  const std::string ext = compoundExtension(target);
  const std::string name = target.filename().string();
  const std::string stem = name.substr(0, name.size() - ext.size());
  const std::string unique = std::to_string(::getpid()) + "-" + std::to_string(temp_counter++);
  return target.parent_path() / ("." + stem + ".partial-" + unique + ext);
}

}  // namespace

AtomicOutput::AtomicOutput(std::filesystem::path target) : target_(std::move(target)), temp_(makeTempPath(target_)) {}

AtomicOutput::~AtomicOutput() {
  if (!committed_) {
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
  }
}

Status AtomicOutput::commit() {
  std::error_code ec;
  if (!std::filesystem::exists(temp_, ec)) return internalError(target_.string() + ": the writer produced no file");
  std::filesystem::rename(temp_, target_, ec);
  if (ec) return internalError(target_.string() + ": cannot move the finished file into place: " + ec.message());
  committed_ = true;
  return {};
}

Status prepareOutputFolder(const std::filesystem::path& target) {
  std::filesystem::path folder = target.parent_path();
  if (folder.empty()) folder = ".";
  std::error_code ec;
  if (std::filesystem::exists(folder, ec)) {
    if (!std::filesystem::is_directory(folder, ec))
      return badInput(folder.string() + ": is not a folder, cannot write " + target.filename().string());
  } else {
    std::filesystem::create_directories(folder, ec);
    if (ec) return badInput(folder.string() + ": cannot create output folder: " + ec.message());
  }
  if (::access(folder.c_str(), W_OK) != 0) return badInput(folder.string() + ": output folder is not writable");
  return {};
}

}  // namespace osteon
