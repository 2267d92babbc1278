#pragma once
// Choosing and opening the tracker back-end: from a display config's tracker
// section, or from `--tracker none|desktop|simulated:FILE|dtrack:PORT|opentrack:PORT`,
// which keeps the config's calibration and ids.

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "common/Expected.h"
#include "device/DisplayConfig.h"
#include "device/TrackerDevice.h"
#include "device/TrackerTimeline.h"

namespace osteon::device {

// `base` with the kind (and port or timeline) the spec names. Errors name the spec.
Expected<TrackerConfig> parseTrackerSpec(const std::string& spec, const TrackerConfig& base);

// Reads a .timeline.json file (formats::readTimeline; the file formats sit above this layer).
using TimelineReader = std::function<Expected<std::vector<TimelineKey>>(const std::filesystem::path&)>;

// opentrack's calibration when the config gives none: its zero (the user's rest
// pose, which opentrack centres on) is the display's rest head, head_mm; its axes
// are the display's (x right, y up, z towards the viewer), its cm become mm.
Pose opentrackAtRest(const DisplayConfig& display);

// The config's tracker, or null for none. Errors: an unreadable timeline, a busy
// port. A desktop tracker is a DesktopTracker: the window's events drive it.
Expected<std::unique_ptr<TrackerDevice>> openTracker(const DisplayConfig& display, const TimelineReader& read_timeline);

}  // namespace osteon::device
