#include "TrackerSetup.h"

#include <cmath>

#include "DesktopTracker.h"
#include "common/Text.h"
#include "device/NetworkTracker.h"
#include "device/SimulatedTracker.h"
#include "io/TimelineFile.h"

namespace osteon::viewer {

Expected<device::TrackerConfig> parseTrackerSpec(const std::string& spec, const device::TrackerConfig& base) {
  const size_t colon = spec.find(':');
  const std::string name = spec.substr(0, colon), arg = colon == std::string::npos ? "" : spec.substr(colon + 1);
  const auto kind = device::parseTrackerKind(name);
  if (!kind)
    return badInput("--tracker: unknown tracker '" + spec +
                    "' (none, desktop, simulated:FILE, dtrack:PORT, opentrack:PORT)");
  device::TrackerConfig t = base;
  t.kind = *kind;
  if (t.kind == device::TrackerKind::Simulated) {
    if (arg.empty()) return badInput("--tracker simulated: needs its timeline, simulated:FILE.timeline.json");
    t.timeline = arg;
  }
  if (t.kind == device::TrackerKind::DTrack2 || t.kind == device::TrackerKind::Opentrack) {
    const auto port = parseNumbers(arg, ',');
    if (!port || port->size() != 1 || port->front() < 1 || port->front() > 65535 ||
        port->front() != std::floor(port->front()))
      return badInput("--tracker " + spec + ": the port must be a number from 1 to 65535");
    t.port = static_cast<uint16_t>(port->front());
  }
  return t;
}

Expected<std::unique_ptr<device::TrackerDevice>> openTracker(const device::DisplayConfig& display) {
  const device::TrackerConfig& t = display.tracker;
  switch (t.kind) {
    case device::TrackerKind::None:
      return std::unique_ptr<device::TrackerDevice>();
    case device::TrackerKind::Desktop:
      return std::unique_ptr<device::TrackerDevice>(new DesktopTracker(display));
    case device::TrackerKind::Simulated: {
      auto keys = io::readTimeline(t.timeline);
      if (!keys) return keys.error();
      return std::unique_ptr<device::TrackerDevice>(new device::SimulatedTracker(std::move(*keys)));
    }
    case device::TrackerKind::DTrack2:
    case device::TrackerKind::Opentrack: {
      device::NetworkTrackerParams p;
      p.protocol = t.kind == device::TrackerKind::DTrack2 ? device::NetworkProtocol::DTrack2
                                                          : device::NetworkProtocol::Opentrack;
      p.port = t.port;
      p.lost_after_s = t.lost_after_s;
      p.tracker_to_display = t.tracker_to_display;
      p.head_body_id = t.head_body_id;
      p.stylus_flystick_id = t.stylus_flystick_id;
      auto tracker = device::NetworkTracker::open(p);
      if (!tracker) return tracker.error();
      return std::unique_ptr<device::TrackerDevice>(std::move(*tracker));
    }
  }
  return internalError("unknown tracker kind");
}

}  // namespace osteon::viewer
