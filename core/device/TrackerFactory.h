#pragma once
// Choosing and opening the tracker back-end (device/TrackerBackends.h): from a
// display config's tracker section, or from `--tracker NAME[:ARG]`, which keeps
// the config's calibration and ids.

#include <memory>
#include <string>

#include "common/Expected.h"
#include "device/DisplayConfig.h"
#include "device/TrackerBackends.h"
#include "device/TrackerDevice.h"

namespace osteon::device {

// `base` with the back-end (and port or timeline) the spec names. Errors name the spec.
Expected<TrackerConfig> parseTrackerSpec(const std::string& spec, const TrackerConfig& base);

// opentrack's calibration when the config gives none: its zero (the user's rest
// pose, which opentrack centres on) is the display's rest head, head_mm; its axes
// are the display's (x right, y up, z towards the viewer), its cm become mm.
Pose opentrackAtRest(const DisplayConfig& display);

// The config's tracker, or null for none. Errors: an unknown type, an unreadable
// timeline, a busy port. A desktop tracker is a DesktopTracker: the window's events drive it.
Expected<std::unique_ptr<TrackerDevice>> openTracker(const DisplayConfig& display, const TimelineReader& read_timeline);

}  // namespace osteon::device
