#pragma once
// Progress reporting from long-running core work to whoever displays it.

#include <functional>
#include <string_view>

namespace osteon {

// Called with the stage's name and the fraction of that stage done, in [0, 1].
// May be called from worker threads, but never concurrently for one task.
using ProgressFn = std::function<void(std::string_view stage, double fraction)>;

inline void report(const ProgressFn& progress, std::string_view stage, double fraction) {
  if (progress) progress(stage, fraction);
}

}  // namespace osteon
