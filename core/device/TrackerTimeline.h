#pragma once
// A scripted timeline of tracker input: stylus and head poses and button states
// at increasing times, for the simulated tracker (tests and demos). Read from
// .timeline.json files by io/TimelineFile.

#include <optional>
#include <vector>

#include "common/Pose.h"

namespace osteon::device {

struct TimelineKey {
  double t_s = 0;                    // seconds from the timeline's start
  std::optional<Pose> stylus, head;  // display space, mm; absent: not tracked at this key
  double big_button = 0;             // pressure 0 … 1
  bool small_button = false;
};

}  // namespace osteon::device
