#pragma once
// A rigid placement of a bone: world = rotation · p + translation, in LPS mm.

#include "common/Vec3.h"

namespace osteon {

struct Pose {
  Mat3 rotation = kIdentity3;
  Vec3 translation_mm{0, 0, 0};

  Vec3 apply(const Vec3& p) const { return rotation * p + translation_mm; }
};

// The placement `inner` followed by `outer`: (outer · inner).apply(p) = outer.apply(inner.apply(p)).
inline Pose operator*(const Pose& outer, const Pose& inner) {
  return {outer.rotation * inner.rotation, outer.apply(inner.translation_mm)};
}

}  // namespace osteon
