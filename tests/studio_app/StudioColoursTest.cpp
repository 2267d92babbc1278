// The studio's colours: no palette colour a bone gets looks like a seed state's
// (a candidate's yellow, a discarded seed's grey), by CIE76 distance in CIELAB.
#include <gtest/gtest.h>

#include <cmath>

#include "StudioView.h"
#include "common/LabelTable.h"

namespace osteon::studio_app {
namespace {

std::array<double, 3> toLab(const Rgb& srgb) {
  auto linear = [](double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); };
  const double r = linear(srgb[0]), g = linear(srgb[1]), b = linear(srgb[2]);
  const double x = (0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.95047;  // D65 white
  const double y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
  const double z = (0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.08883;
  auto f = [](double t) { return t > 0.008856 ? std::cbrt(t) : 7.787 * t + 16.0 / 116; };
  return {116 * f(y) - 16, 500 * (f(x) - f(y)), 200 * (f(y) - f(z))};
}

double deltaE(const Rgb& a, const Rgb& b) {
  const auto p = toLab(a), q = toLab(b);
  return std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
}

TEST(StudioColours, NoPaletteColourLooksLikeACandidateOrADiscardedSeed) {
  EXPECT_NEAR(deltaE({1, 1, 1}, {0, 0, 0}), 100, 0.01);  // white to black: the scale's 100
  for (size_t n = 0; n < 24; ++n) {                      // the palette and its wrap-around
    EXPECT_GE(deltaE(defaultLabelColor(n), kCandidateSeedColour), 30) << "palette colour " << n;
    EXPECT_GE(deltaE(defaultLabelColor(n), kDiscardedSeedColour), 30) << "palette colour " << n;
  }
}

}  // namespace
}  // namespace osteon::studio_app
