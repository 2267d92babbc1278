#pragma once
// The simulated back-end: plays a timeline of stylus and head poses and button
// states, deterministically (tests and demos). Between two keys, positions and
// pressure are interpolated linearly and rotations along the shortest arc;
// the small button keeps the earlier key's state. Before the first key the
// device is not connected; after the last it holds the last key.
//
//   {"osteon_timeline": 1,
//    "keys": [{"t": 0.0, "stylus": {"position_mm": [0, 0, 300]}, "head": {"position_mm": [0, 0, 600]}},
//             {"t": 1.5, "stylus": {"position_mm": [10, 0, 280], "rotation": [[1,0,0],[0,1,0],[0,0,1]]},
//              "big_button": 1.0, "small_button": false}]}

#include <filesystem>
#include <vector>

#include "common/Expected.h"
#include "device/TrackerDevice.h"

namespace osteon::device {

struct TimelineKey {
  double t_s = 0;
  std::optional<TrackedPose> stylus, head;  // absent: not tracked at this key
  double big_button = 0;
  bool small_button = false;
};

// Keys in increasing time; errors name the file and the key.
Expected<std::vector<TimelineKey>> parseTimeline(const std::string& json_text, const std::string& file);
Expected<std::vector<TimelineKey>> readTimeline(const std::filesystem::path& path);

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
