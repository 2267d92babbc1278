#pragma once
// What the osteon executable prints: results on stdout; progress, warnings and
// errors on stderr, as --quiet and --verbose ask.

#include <chrono>
#include <string>
#include <string_view>

#include "common/Progress.h"

namespace osteon::app {

enum class Verbosity { Quiet, Normal, Verbose };

class Console {
 public:
  Verbosity verbosity = Verbosity::Normal;

  void info(const std::string& line) const;     // not in --quiet
  void detail(const std::string& line) const;   // only in --verbose
  void warning(const std::string& line) const;  // always, on stderr
  void error(const std::string& line) const;    // always, on stderr

  // A progress callback drawing a bar on stderr when it is a terminal (not in
  // --quiet); it stays hidden for work that ends within a second.
  ProgressFn progressBar() const;
  // Ends the current bar's line, if one was drawn.
  void endProgress() const;
};

// Wall-clock timing of a stage, for summaries.
class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

 private:
  std::chrono::steady_clock::time_point start_;
};

std::string formatBytes(uintmax_t bytes);
std::string formatSeconds(double seconds);

}  // namespace osteon::app
