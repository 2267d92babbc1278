#pragma once
// Moving smoothly from one pose to another: the translation along the straight
// line, the rotation about its one axis (the shortest turn), both by the same
// fraction. For a head easing back to rest, and for animated bone poses.

#include "common/Pose.h"

namespace osteon {

// The pose a fraction `t` (0 … 1) of the way from `from` to `to`: t = 0 gives
// `from`, t = 1 gives `to`. Both rotations must be proper rotations.
Pose blendPoses(const Pose& from, const Pose& to, double t);

// 0 → 0, 1 → 1, with zero slope at both ends (3t² − 2t³); clamped outside 0 … 1.
double smoothStep(double t);

}  // namespace osteon
