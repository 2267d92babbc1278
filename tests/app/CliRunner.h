#pragma once
// Running the osteon executable from tests, capturing what it prints.

#include <sys/wait.h>
#include <array>
#include <cstdio>
#include <string>

namespace osteon::test {

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// Runs a shell command line, capturing stdout and stderr together.
inline CommandResult run(const std::string& command_line) {
  const std::string command = command_line + " 2>&1";
  CommandResult result;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return result;
  std::array<char, 4096> buffer{};
  size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.output.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

inline CommandResult osteon(const std::string& arguments) {
  return run(std::string(OSTEON_EXECUTABLE) + " " + arguments);
}

}  // namespace osteon::test
