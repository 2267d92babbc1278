#include "device/SimulatedTracker.h"

#include <algorithm>
#include <cmath>

#include "common/Text.h"
#include "device/TrackerBackends.h"

namespace osteon::device {
namespace {

// The rotation taking `a` towards `b` by the fraction s, along the shortest arc.
Mat3 interpolate(const Mat3& a, const Mat3& b, double s) {
  const Mat3 relative = transposed(a) * b;
  const double angle = rotationAngle(relative);
  if (angle < 1e-12) return a;
  Vec3 axis{relative[2][1] - relative[1][2], relative[0][2] - relative[2][0], relative[1][0] - relative[0][1]};
  if (norm(axis) < 1e-9) {
    // A half turn: R + I has the axis (times 2 its component) in each column; take the longest.
    for (int c = 0; c < 3; ++c) {
      const Vec3 candidate{relative[0][c] + (c == 0), relative[1][c] + (c == 1), relative[2][c] + (c == 2)};
      if (norm(candidate) > norm(axis)) axis = candidate;
    }
  }
  return a * axisAngleRotation(axis, s * angle);
}

std::optional<Pose> between(const std::optional<Pose>& a, const std::optional<Pose>& b, double s) {
  if (!a || !b) return s < 1 ? a : b;
  Pose p;
  p.translation_mm = a->translation_mm + s * (b->translation_mm - a->translation_mm);
  p.rotation = interpolate(a->rotation, b->rotation, s);
  return p;
}

}  // namespace

SimulatedTracker::SimulatedTracker(std::vector<TimelineKey> keys, double start_s)
    : keys_(std::move(keys)), start_s_(start_s) {}

DeviceState SimulatedTracker::poll(double now_s) {
  DeviceState state;
  const double t = now_s - start_s_;
  if (keys_.empty() || t < keys_.front().t_s) return state;  // not started: not connected
  state.connected = true;
  state.time_s = t;
  auto next = std::upper_bound(keys_.begin(), keys_.end(), t, [](double v, const TimelineKey& k) { return v < k.t_s; });
  const TimelineKey& a = *(next - 1);
  if (next == keys_.end()) {
    state.stylus = a.stylus;
    state.head = a.head;
    state.big_button = a.big_button;
    state.small_button = a.small_button;
    return state;
  }
  const TimelineKey& b = *next;
  const double s = (t - a.t_s) / (b.t_s - a.t_s);
  state.stylus = between(a.stylus, b.stylus, s);
  state.head = between(a.head, b.head, s);
  state.big_button = a.big_button + s * (b.big_button - a.big_button);
  state.small_button = a.small_button;
  return state;
}

std::string SimulatedTracker::describe() const {
  return "simulated tracker: " + std::to_string(keys_.size()) + " keys over " +
         formatNumber(keys_.empty() ? 0.0 : keys_.back().t_s) + " s";
}

namespace detail {
extern const TrackerBackend kSimulatedBackend{
    "simulated", nullptr, TrackerArgument::File, "plays a .timeline.json of stylus and head poses (tests, demos)",
    [](const DisplayConfig& display, const TimelineReader& read_timeline) -> Expected<std::unique_ptr<TrackerDevice>> {
      if (!read_timeline) return internalError("a simulated tracker needs a timeline reader");
      auto keys = read_timeline(display.tracker.timeline);
      if (!keys) return keys.error();
      return std::unique_ptr<TrackerDevice>(new SimulatedTracker(std::move(*keys)));
    }};
}  // namespace detail

}  // namespace osteon::device
