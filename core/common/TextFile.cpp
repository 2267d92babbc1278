#include "common/TextFile.h"

#include <fstream>
#include <sstream>
#include <system_error>

#include "common/AtomicFile.h"

namespace osteon {

Expected<std::string> readTextFile(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return badInput(path.string() + ": no such file");
  if (std::filesystem::is_directory(path, ec)) return badInput(path.string() + ": is a folder, expected a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) return badInput(path.string() + ": cannot open for reading");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Status writeTextFile(const std::string& text, const std::filesystem::path& path) {
  if (Status s = prepareOutputFolder(path); !s) return s;
  AtomicOutput output(path);
  {
    std::ofstream out(output.tempPath(), std::ios::binary);
    out << text;
    if (!out.flush()) return internalError(path.string() + ": cannot write");
  }
  return output.commit();
}

}  // namespace osteon
