#pragma once
// The tracker back-ends, one row each: the name `--tracker` and a display
// config's `tracker: type:` use, what follows the name in `--tracker NAME:ARG`,
// the help line, and the opener. Help texts, config validation and the factory
// read this table. A new back-end is its file (its device and its row, e.g.
// SpaceMouseTracker.cpp), its row's line in TrackerBackends.cpp and its line in
// CMakeLists.txt; a new network protocol's packet decoder opens a NetworkTracker,
// and its fuzz target fuzz/targets/NAME_packet.cpp is built by its name.

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "common/Expected.h"
#include "device/DisplayConfig.h"
#include "device/TrackerDevice.h"
#include "device/TrackerTimeline.h"

namespace osteon::device {

// Reads a .timeline.json file (formats::readTimeline; the file formats sit above this layer).
using TimelineReader = std::function<Expected<std::vector<TimelineKey>>(const std::filesystem::path&)>;

enum class TrackerArgument {
  None,  // "desktop"
  File,  // "simulated:FILE": TrackerConfig::timeline
  Port,  // "dtrack:PORT": TrackerConfig::port, 1 … 65535
};

struct TrackerBackend {
  const char* name;   // lower case
  const char* alias;  // another name accepted, or nullptr
  TrackerArgument argument;
  const char* help;  // for --tracker's help, after "NAME[:ARG]"
  // The display's tracker (display.tracker), or null for none. Errors: an
  // unreadable timeline, a busy port, no daemon.
  Expected<std::unique_ptr<TrackerDevice>> (*open)(const DisplayConfig& display, const TimelineReader& read_timeline);
};

const std::vector<TrackerBackend>& trackerBackends();

// By name or alias, case-insensitive; nullptr for an unknown name.
const TrackerBackend* trackerBackendNamed(std::string_view name);

// "none, desktop, simulated:FILE, dtrack:PORT, …", for messages.
std::string trackerSpecList();

// "unknown tracker 'NAME' (none, desktop, …)".
std::string unknownTrackerText(const std::string& name);

// One line per back-end, "NAME[:ARG]: help", for --tracker's help.
std::string trackerHelp();

}  // namespace osteon::device
