#pragma once
// The device layer's tracking half, modelled on the Leonar3Do API: a 6-DOF stylus
// with a pressure-sensitive big button and a small button, and tracked glasses.
// Each back-end (device/TrackerBackends.h) fills the same state;
// the viewer polls it once per frame and never waits.

#include <cstdint>
#include <optional>
#include <string>

#include "common/Pose.h"
#include "device/TrackerPackets.h"

namespace osteon::device {

struct DeviceState {
  double time_s = 0;           // when the newest sample was taken, on the device's clock
  bool connected = false;      // a sample arrived within the back-end's timeout
  std::optional<Pose> stylus;  // display space (after calibration), mm
  std::optional<Pose> head;    // the glasses: the point between the eyes, display space;
                               // none in a connected sample: the glasses' body is not seen
  double big_button = 0;       // pressure, 0 (released) … 1 (fully pressed)
  bool small_button = false;
  uint64_t packets = 0;    // network back-ends: datagrams accepted …
  uint64_t dropped = 0;    // … and malformed or truncated ones counted and dropped
  uint64_t bad_lines = 0;  // DTrack2: malformed lines skipped in accepted datagrams
};

// The big button counts as held from this pressure on.
inline constexpr double kBigButtonHeld = 0.5;

// poll() and describe() are called from one thread at a time (the viewer's);
// back-ends that receive on a thread of their own guard their state.
class TrackerDevice {
 public:
  virtual ~TrackerDevice() = default;
  // The newest state at time `now_s` (seconds on the caller's clock: the viewer's
  // frame time; the simulated back-end plays its timeline on it).
  virtual DeviceState poll(double now_s) = 0;
  // One line for the overlay and logs, e.g. "DTrack2 on UDP port 5000".
  virtual std::string describe() const = 0;
};

}  // namespace osteon::device
