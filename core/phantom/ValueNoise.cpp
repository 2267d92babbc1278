#include "phantom/ValueNoise.h"

#include <cmath>

namespace osteon::phantom {

uint64_t splitMix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

double ValueNoise::lattice(int64_t x, int64_t y, int64_t z) const {
  uint64_t h = splitMix64(seed_ ^ static_cast<uint64_t>(x) * 0x8da6b343ULL);
  h = splitMix64(h ^ static_cast<uint64_t>(y) * 0xd8163841ULL);
  h = splitMix64(h ^ static_cast<uint64_t>(z) * 0xcb1ab31fULL);
  return static_cast<double>(h >> 11) * (1.0 / 9007199254740992.0);
}

double ValueNoise::at(const Vec3& p_mm, double feature_mm) const {
  const double fx = p_mm[0] / feature_mm, fy = p_mm[1] / feature_mm, fz = p_mm[2] / feature_mm;
  const double x0 = std::floor(fx), y0 = std::floor(fy), z0 = std::floor(fz);
  const auto fade = [](double t) { return t * t * (3 - 2 * t); };
  const double tx = fade(fx - x0), ty = fade(fy - y0), tz = fade(fz - z0);
  const int64_t ix = static_cast<int64_t>(x0), iy = static_cast<int64_t>(y0), iz = static_cast<int64_t>(z0);
  double c[2][2];
  for (int dz = 0; dz < 2; ++dz)
    for (int dy = 0; dy < 2; ++dy) {
      const double a = lattice(ix, iy + dy, iz + dz), b = lattice(ix + 1, iy + dy, iz + dz);
      c[dz][dy] = a + (b - a) * tx;
    }
  const double near = c[0][0] + (c[0][1] - c[0][0]) * ty;
  const double far = c[1][0] + (c[1][1] - c[1][0]) * ty;
  return near + (far - near) * tz;
}

double ValueNoise::fractal(const Vec3& p_mm, double feature_mm) const {
  return (2.0 * at(p_mm, feature_mm) + at(p_mm, 0.5 * feature_mm)) / 3.0;
}

}  // namespace osteon::phantom
