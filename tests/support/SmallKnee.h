#pragma once
// The knee phantom at fewer voxels (the same anatomy over the same extent), made
// once per size in a test process: for tests that need real bones quickly.
// Header-only: the test executables that use it link osteon_phantom themselves.

#include <map>
#include <mutex>

#include "phantom/KneePhantom.h"

namespace osteon::test {

inline const phantom::KneePhantom& smallKnee(const Index3& size) {
  static std::mutex mutex;
  static std::map<Index3, phantom::KneePhantom> made;
  std::lock_guard<std::mutex> lock(mutex);
  auto at = made.find(size);
  if (at == made.end()) {
    phantom::PhantomParams params;
    params.size = size;
    at = made.emplace(size, std::move(*phantom::makeKneePhantom(params))).first;
  }
  return at->second;
}

}  // namespace osteon::test
