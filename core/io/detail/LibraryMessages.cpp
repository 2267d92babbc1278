#include "detail/LibraryMessages.h"

#include <regex>
#include <vector>

#include "common/Text.h"

namespace osteon::io {

std::string mostSpecificLine(const std::string& library_message) {
  // The innermost cause comes last in both ITK's and teem's messages.
  std::string line;
  for (const std::string& l : split(library_message, '\n'))
    if (!trim(l).empty()) line = trim(l);
  static const std::regex itk_prefix(R"(^itk::ERROR: \w+\(0x[0-9a-fA-F]+\): )");
  static const std::regex teem_prefix(R"(^\[\w+\] \w+: )");
  line = std::regex_replace(line, itk_prefix, "");
  line = std::regex_replace(line, teem_prefix, "");
  return line.empty() ? "unknown library error" : line;
}

}  // namespace osteon::io
