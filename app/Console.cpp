#include "Console.h"

#include <unistd.h>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

namespace osteon::app {
namespace {

struct BarState {
  Stopwatch clock;
  std::string stage;
  int drawn_percent = -1;
  bool visible = false;
};

// One bar at a time for the whole process.
std::shared_ptr<BarState>& currentBar() {
  static std::shared_ptr<BarState> bar;
  return bar;
}

}  // namespace

void Console::info(const std::string& line) const {
  if (verbosity != Verbosity::Quiet) std::cout << line << '\n' << std::flush;
}
void Console::detail(const std::string& line) const {
  if (verbosity == Verbosity::Verbose) std::cerr << line << '\n';
}
void Console::warning(const std::string& line) const {
  endProgress();
  std::cerr << "osteon: warning: " << line << '\n';
}
void Console::error(const std::string& line) const {
  endProgress();
  std::cerr << "osteon: error: " << line << '\n';
}

ProgressFn Console::progressBar() const {
  const bool terminal = ::isatty(STDERR_FILENO) != 0;
  if (verbosity == Verbosity::Quiet) return {};
  auto state = std::make_shared<BarState>();
  currentBar() = state;
  const bool verbose = verbosity == Verbosity::Verbose;
  return [state, terminal, verbose](std::string_view stage, double fraction) {
    if (stage != state->stage) {
      if (state->visible) std::cerr << '\n';
      state->visible = false;
      state->stage = std::string(stage);
      state->drawn_percent = -1;
      if (!terminal && verbose) std::cerr << "  " << stage << " …\n";
    }
    if (!terminal || state->clock.seconds() < 1.0) return;
    const int percent = static_cast<int>(fraction * 100.0 + 0.5);
    if (percent == state->drawn_percent) return;
    state->drawn_percent = percent;
    constexpr int kWidth = 30;
    const int filled = percent * kWidth / 100;
    std::cerr << '\r' << '[' << std::string(filled, '#') << std::string(kWidth - filled, ' ') << "] " << percent << "% "
              << stage << "\x1b[K" << std::flush;
    state->visible = true;
  };
}

void Console::endProgress() const {
  std::shared_ptr<BarState>& bar = currentBar();
  if (bar && bar->visible) std::cerr << '\n';
  if (bar) bar->visible = false;
}

std::string formatBytes(uintmax_t bytes) {
  std::ostringstream s;
  s.precision(1);
  s << std::fixed;
  if (bytes >= 1u << 20)
    s << bytes / double(1u << 20) << " MiB";
  else if (bytes >= 1u << 10)
    s << bytes / double(1u << 10) << " KiB";
  else
    s << bytes << " B";
  return s.str();
}

std::string formatSeconds(double seconds) {
  std::ostringstream s;
  s.precision(seconds < 10 ? 2 : 1);
  s << std::fixed << seconds << " s";
  return s.str();
}

}  // namespace osteon::app
