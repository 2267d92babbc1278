#pragma once
// Choosing and opening the tracker back-end: from a display config's tracker
// section, or from `--tracker none|desktop|simulated:FILE|dtrack:PORT|opentrack:PORT`,
// which keeps the config's calibration and ids.

#include <memory>
#include <string>

#include "common/Expected.h"
#include "device/DisplayConfig.h"
#include "device/TrackerDevice.h"

namespace osteon::viewer {

// `base` with the kind (and port or timeline) the spec names. Errors name the spec.
Expected<device::TrackerConfig> parseTrackerSpec(const std::string& spec, const device::TrackerConfig& base);

// The config's tracker, or null for none. Errors: an unreadable timeline, a busy port.
Expected<std::unique_ptr<device::TrackerDevice>> openTracker(const device::DisplayConfig& display);

}  // namespace osteon::viewer
