#include "device/DisplayConfig.h"

#include <algorithm>
#include <cmath>

#include "common/Text.h"
#include "device/TrackerBackends.h"

namespace osteon::device {
namespace {

constexpr double kRightAngleTolerance = 1e-3;  // |cos| of the corner angle
constexpr double kMinEyeToScreenMm = 50;

std::string screenName(const DisplayConfig& c, size_t s) {
  return "screens[" + std::to_string(s) + "]" + (c.screens[s].name.empty() ? "" : " (" + c.screens[s].name + ")");
}

Status checkScreen(const DisplayConfig& c, size_t s) {
  const ScreenConfig& screen = c.screens[s];
  const std::string where = screenName(c, s);
  const Vec3 right = screen.corners.lower_right - screen.corners.lower_left;
  const Vec3 up = screen.corners.upper_left - screen.corners.lower_left;
  if (norm(right) < 1 || norm(up) < 1) return badInput(where + ": its corners are less than 1 mm apart");
  if (std::abs(dot(right, up)) > kRightAngleTolerance * norm(right) * norm(up))
    return badInput(where + ": lower_left → lower_right and lower_left → upper_left are not at a right angle");
  if (screen.window >= c.windows.size()) return badInput(where + ": no such window");
  const ViewportFraction& v = screen.viewport;
  if (v.width <= 0 || v.height <= 0 || v.x < 0 || v.y < 0 || v.x + v.width > 1 + 1e-9 || v.y + v.height > 1 + 1e-9)
    return badInput(where + ": viewport must lie within its window (fractions 0 … 1: x, y, width, height)");
  if (distanceToScreen(screen.corners, c.head_mm) < kMinEyeToScreenMm)
    return badInput(where +
                    ": head_mm is not in front of it (its front is the side right × up points to; "
                    "list the corners as seen from the viewer)");
  return {};
}

}  // namespace

std::optional<StereoMode> parseStereoMode(const std::string& name) {
  const std::string n = toLower(name);
  if (n == "mono" || n == "off") return StereoMode::Mono;
  if (n == "quad-buffer" || n == "quad") return StereoMode::QuadBuffer;
  if (n == "anaglyph") return StereoMode::Anaglyph;
  if (n == "side-by-side") return StereoMode::SideBySide;
  if (n == "top-bottom") return StereoMode::TopBottom;
  if (n == "row-interleaved") return StereoMode::RowInterleaved;
  if (n == "column-interleaved") return StereoMode::ColumnInterleaved;
  if (n == "checkerboard") return StereoMode::Checkerboard;
  return std::nullopt;
}

const char* stereoModeNames() {
  return "mono, quad-buffer, anaglyph, side-by-side, top-bottom, row-interleaved, column-interleaved, checkerboard";
}

double DisplayConfig::headToFirstScreen() const {
  return screens.empty() ? head_mm[2] : distanceToScreen(screens.front().corners, head_mm);
}

double DisplayConfig::sceneDistance() const { return scene_distance_mm.value_or(headToFirstScreen()); }

double DisplayConfig::stylusDepth() const {
  constexpr double kInFrontOfSceneMm = 150;
  return tracker.stylus_depth_mm.value_or(headToFirstScreen() - sceneDistance() + kInFrontOfSceneMm);
}

DisplayConfig singleScreenDisplay(double width_mm, double height_mm, double distance_mm, double interpupillary_mm,
                                  int width_px, int height_px) {
  DisplayConfig c;
  c.interpupillary_mm = interpupillary_mm;
  c.head_mm = {0, 0, distance_mm};
  WindowConfig window;
  window.name = "monitor";
  window.width = width_px;
  window.height = height_px;
  c.windows.push_back(window);
  const double w = width_mm / 2, h = height_mm / 2;
  c.screens.push_back({"monitor", {{-w, -h, 0}, {w, -h, 0}, {-w, h, 0}}, 0, {}});
  return c;
}

Status validateDisplay(const DisplayConfig& c) {
  if (c.screens.empty()) return badInput("screens: at least one screen is needed");
  if (c.windows.empty()) return badInput("windows: at least one window is needed");
  for (size_t s = 0; s < c.screens.size(); ++s)
    if (Status status = checkScreen(c, s); !status) return status;
  if (!c.overlay_screen.empty() && std::none_of(c.screens.begin(), c.screens.end(),
                                                [&](const ScreenConfig& s) { return s.name == c.overlay_screen; }))
    return badInput("overlay_screen: no screen named '" + c.overlay_screen + "'");
  for (size_t w = 0; w < c.windows.size(); ++w) {
    bool shown = false;
    for (const ScreenConfig& s : c.screens) shown = shown || s.window == w;
    if (!shown) return badInput("windows[" + std::to_string(w) + "] (" + c.windows[w].name + "): shows no screen");
  }
  const TrackerBackend* tracker = trackerBackendNamed(c.tracker.type);
  if (!tracker) return badInput("tracker: " + unknownTrackerText(c.tracker.type));
  if (tracker->argument == TrackerArgument::File && c.tracker.timeline.empty())
    return badInput("tracker: a " + c.tracker.type + " tracker needs its timeline");
  return {};
}

}  // namespace osteon::device
