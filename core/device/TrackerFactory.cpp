#include "device/TrackerFactory.h"

#include <cmath>

#include "common/Text.h"
#include "device/DesktopTracker.h"
#include "device/NetworkTracker.h"
#include "device/SimulatedTracker.h"

namespace osteon::device {

Expected<TrackerConfig> parseTrackerSpec(const std::string& spec, const TrackerConfig& base) {
  const size_t colon = spec.find(':');
  const std::string name = spec.substr(0, colon), arg = colon == std::string::npos ? "" : spec.substr(colon + 1);
  const auto kind = parseTrackerKind(name);
  if (!kind)
    return badInput("--tracker: unknown tracker '" + spec +
                    "' (none, desktop, simulated:FILE, dtrack:PORT, opentrack:PORT)");
  TrackerConfig t = base;
  t.kind = *kind;
  if (t.kind == TrackerKind::Simulated) {
    if (arg.empty()) return badInput("--tracker simulated: needs its timeline, simulated:FILE.timeline.json");
    t.timeline = arg;
  }
  if (t.kind == TrackerKind::DTrack2 || t.kind == TrackerKind::Opentrack) {
    const auto port = parseNumbers(arg, ',');
    if (!port || port->size() != 1 || port->front() < 1 || port->front() > 65535 ||
        port->front() != std::floor(port->front()))
      return badInput("--tracker " + spec + ": the port must be a number from 1 to 65535");
    t.port = static_cast<uint16_t>(port->front());
  }
  return t;
}

Pose opentrackAtRest(const DisplayConfig& display) { return Pose{kIdentity3, display.head_mm}; }

Expected<std::unique_ptr<TrackerDevice>> openTracker(const DisplayConfig& display,
                                                     const TimelineReader& read_timeline) {
  const TrackerConfig& t = display.tracker;
  switch (t.kind) {
    case TrackerKind::None:
      return std::unique_ptr<TrackerDevice>();
    case TrackerKind::Desktop:
      return std::unique_ptr<TrackerDevice>(new DesktopTracker(display));
    case TrackerKind::Simulated: {
      if (!read_timeline) return internalError("a simulated tracker needs a timeline reader");
      auto keys = read_timeline(t.timeline);
      if (!keys) return keys.error();
      return std::unique_ptr<TrackerDevice>(new SimulatedTracker(std::move(*keys)));
    }
    case TrackerKind::DTrack2:
    case TrackerKind::Opentrack: {
      NetworkTrackerParams p;
      p.protocol = t.kind == TrackerKind::DTrack2 ? NetworkProtocol::DTrack2 : NetworkProtocol::Opentrack;
      p.port = t.port;
      p.lost_after_s = t.lost_after_s;
      p.tracker_to_display = t.tracker_to_display;
      if (t.kind == TrackerKind::Opentrack && !t.calibrated) p.tracker_to_display = opentrackAtRest(display);
      p.head_body_id = t.head_body_id;
      p.stylus_flystick_id = t.stylus_flystick_id;
      auto tracker = NetworkTracker::open(p);
      if (!tracker) return tracker.error();
      return std::unique_ptr<TrackerDevice>(std::move(*tracker));
    }
  }
  return internalError("unknown tracker kind");
}

}  // namespace osteon::device
