#include "device/TrackerBackends.h"

#include "common/Text.h"

namespace osteon::device {
namespace detail {
// Each in its back-end's file.
extern const TrackerBackend kDesktopBackend, kSimulatedBackend, kDTrackBackend, kOpentrackBackend, kSpaceMouseBackend;
}  // namespace detail

namespace {

const TrackerBackend kNoTracker{"none", nullptr, TrackerArgument::None, "no tracker (the default)",
                                [](const DisplayConfig&, const TimelineReader&) {
                                  return Expected<std::unique_ptr<TrackerDevice>>(std::unique_ptr<TrackerDevice>());
                                }};

std::string specOf(const TrackerBackend& b) {
  switch (b.argument) {
    case TrackerArgument::File:
      return std::string(b.name) + ":FILE";
    case TrackerArgument::Port:
      return std::string(b.name) + ":PORT";
    case TrackerArgument::None:
      break;
  }
  return b.name;
}

}  // namespace

const std::vector<TrackerBackend>& trackerBackends() {
  static const std::vector<TrackerBackend> backends = {kNoTracker,
                                                       detail::kDesktopBackend,
                                                       detail::kSimulatedBackend,
                                                       detail::kDTrackBackend,
                                                       detail::kOpentrackBackend,
                                                       detail::kSpaceMouseBackend};
  return backends;
}

const TrackerBackend* trackerBackendNamed(std::string_view name) {
  const std::string n = toLower(name);
  for (const TrackerBackend& b : trackerBackends())
    if (n == b.name || (b.alias && n == b.alias)) return &b;
  return nullptr;
}

std::string trackerSpecList() {
  std::string list;
  for (const TrackerBackend& b : trackerBackends()) list += (list.empty() ? "" : ", ") + specOf(b);
  return list;
}

std::string unknownTrackerText(const std::string& name) {
  return "unknown tracker '" + name + "' (" + trackerSpecList() + ")";
}

std::string trackerHelp() {
  std::string help;
  for (const TrackerBackend& b : trackerBackends()) help += "\n  " + specOf(b) + ": " + b.help;
  return help;
}

}  // namespace osteon::device
