#pragma once
// Deterministic procedural noise for tissue textures: smooth value noise on a
// hashed integer lattice, so any point can be evaluated independently (and in
// any thread order) with the same result for the same seed.

#include <cstdint>

#include "common/Vec3.h"

namespace osteon::phantom {

class ValueNoise {
 public:
  explicit ValueNoise(uint64_t seed) : seed_(seed) {}
  // Smooth noise in [0, 1] with features about `feature_mm` apart.
  double at(const Vec3& p_mm, double feature_mm) const;
  // Two octaves summed, in [0, 1].
  double fractal(const Vec3& p_mm, double feature_mm) const;

 private:
  double lattice(int64_t x, int64_t y, int64_t z) const;
  uint64_t seed_;
};

// SplitMix64: a well-mixed 64-bit hash, for seeding per-slice random generators.
uint64_t splitMix64(uint64_t x);

}  // namespace osteon::phantom
