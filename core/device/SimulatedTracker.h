#pragma once
// The simulated back-end: plays a timeline of stylus and head poses and button
// states, deterministically (tests and demos). Between two keys, positions and
// pressure are interpolated linearly and rotations along the shortest arc;
// the small button keeps the earlier key's state. Before the first key the
// device is not connected; after the last it holds the last key.
// Timelines are read by io/TimelineFile.

#include <vector>

#include "device/TrackerDevice.h"
#include "device/TrackerTimeline.h"

namespace osteon::device {

class SimulatedTracker : public TrackerDevice {
 public:
  // `start_s`: the caller's time at which the timeline's t = 0 plays.
  SimulatedTracker(std::vector<TimelineKey> keys, double start_s = 0);
  DeviceState poll(double now_s) override;
  std::string describe() const override;

 private:
  std::vector<TimelineKey> keys_;
  double start_s_;
};

}  // namespace osteon::device
