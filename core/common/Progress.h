#pragma once
// Progress reporting from long-running core work to whoever displays it.

#include <exception>
#include <functional>
#include <string_view>

namespace osteon {

// Called with the stage's name and the fraction of that stage done, in [0, 1].
// May be called from worker threads, but never concurrently for one task.
using ProgressFn = std::function<void(std::string_view stage, double fraction)>;

// Thrown by a progress function to stop the work reporting to it (the studio's
// Cancel). Work that reports progress changes its outputs only once it is done,
// so a cancelled action leaves everything as it was.
struct Cancelled : std::exception {
  const char* what() const noexcept override { return "cancelled"; }
};

inline void report(const ProgressFn& progress, std::string_view stage, double fraction) {
  if (progress) progress(stage, fraction);
}

}  // namespace osteon
