#pragma once
// Module-internal: turns a library's multi-line error text (ITK exception
// descriptions, teem's biff stacks) into the one most specific line.

#include <string>

namespace osteon::io {

std::string mostSpecificLine(const std::string& library_message);

}  // namespace osteon::io
