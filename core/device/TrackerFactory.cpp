#include "device/TrackerFactory.h"

#include <cmath>

#include "common/Text.h"

namespace osteon::device {

Expected<TrackerConfig> parseTrackerSpec(const std::string& spec, const TrackerConfig& base) {
  const size_t colon = spec.find(':');
  const std::string name = spec.substr(0, colon), arg = colon == std::string::npos ? "" : spec.substr(colon + 1);
  const TrackerBackend* backend = trackerBackendNamed(name);
  if (!backend) return badInput("--tracker: " + unknownTrackerText(spec));
  TrackerConfig t = base;
  t.type = backend->name;
  if (backend->argument == TrackerArgument::File) {
    if (arg.empty())
      return badInput("--tracker " + name + ": needs its file, " + backend->name + ":FILE (" + backend->help + ")");
    t.timeline = arg;
  }
  if (backend->argument == TrackerArgument::Port) {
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
  const TrackerBackend* backend = trackerBackendNamed(display.tracker.type);
  if (!backend) return badInput("tracker: " + unknownTrackerText(display.tracker.type));
  return backend->open(display, read_timeline);
}

}  // namespace osteon::device
