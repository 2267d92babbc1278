#include "formats/DisplayConfigFile.h"

#include <yaml-cpp/yaml.h>

#include "common/TextFile.h"
#include "detail/YamlMapReader.h"
#include "device/TrackerBackends.h"

namespace osteon::formats {
namespace {

using device::DisplayConfig;

Status readTracker(MapReader map, const std::filesystem::path& folder, device::TrackerConfig& t) {
  std::string type = "none", timeline;
  map.text("type", type);
  if (const device::TrackerBackend* backend = device::trackerBackendNamed(type))
    t.type = backend->name;
  else
    map.fail(map.where("type") + ": " + device::unknownTrackerText(type));
  map.text("timeline", timeline);
  if (!timeline.empty())
    t.timeline = std::filesystem::path(timeline).is_absolute() ? std::filesystem::path(timeline) : folder / timeline;
  int port = t.port;
  map.integer("port", port, 1, 65535);
  t.port = static_cast<uint16_t>(port);
  map.integer("head_body_id", t.head_body_id, 0, 1000);
  map.integer("stylus_flystick_id", t.stylus_flystick_id, 0, 1000);
  map.range("lost_after_s", t.lost_after_s, 0.01, 60);
  map.range("stylus_depth_mm", t.stylus_depth_mm, -2000, 2000);
  if (map.has("tracker_to_display")) {
    t.calibrated = true;
    MapReader calibration = map.child("tracker_to_display");
    calibration.rotation("rotation", t.tracker_to_display.rotation);
    calibration.vec3("translation_mm", t.tracker_to_display.translation_mm, false);
    if (Status s = calibration.finish(); !s) return s.error();
  }
  return map.finish();
}

Status readWindow(MapReader map, device::WindowConfig& w) {
  map.text("name", w.name);
  map.integer("screen", w.screen, 0, 63);
  map.integer("x", w.x, -32768, 32767);
  map.integer("y", w.y, -32768, 32767);
  map.integer("width", w.width, 64, 16384);
  map.integer("height", w.height, 64, 16384);
  map.flag("fullscreen", w.fullscreen);
  map.flag("decoration", w.decoration);
  return map.finish();
}

Status readScreen(MapReader map, const std::vector<device::WindowConfig>& windows, device::ScreenConfig& s) {
  map.text("name", s.name);
  map.vec3("lower_left_mm", s.corners.lower_left, true);
  map.vec3("lower_right_mm", s.corners.lower_right, true);
  map.vec3("upper_left_mm", s.corners.upper_left, true);
  std::string window = windows.size() == 1 ? windows.front().name : "";
  if (windows.size() > 1 && !map.has("window") && map.ok()) map.fail(map.where("window") + ": which window shows it?");
  map.text("window", window);
  if (map.ok()) {
    s.window = windows.size();
    for (size_t w = 0; w < windows.size(); ++w)
      if (windows[w].name == window) s.window = w;
    if (s.window == windows.size()) map.fail(map.where("window") + ": no window named '" + window + "'");
  }
  double viewport[4] = {0, 0, 1, 1};
  map.numbers("viewport", viewport, 4, false);
  s.viewport = {viewport[0], viewport[1], viewport[2], viewport[3]};
  return map.finish();
}

// A non-empty list of maps under `key`, each read by read_one(reader of "key[i]", item).
template <class T, class ReadOne>
Status readList(MapReader& root, const std::string& key, std::vector<T>& out, ReadOne read_one) {
  const YAML::Node list = root.take(key);
  if (!root.ok()) return root.finish();
  if (!list || !list.IsSequence() || list.size() == 0) return badInput(root.where(key) + ": must be a list, not empty");
  for (size_t i = 0; i < list.size(); ++i) {
    T item;
    if (Status s = read_one(root.element(list, key, i), item); !s) return s.error();
    out.push_back(item);
  }
  return {};
}

Expected<DisplayConfig> readDisplayConfigNodes(const std::string& yaml_text, const std::string& file,
                                               const std::filesystem::path& folder) {
  YAML::Node root_node;
  try {
    root_node = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    return badInput(file + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML (" + e.msg + ")");
  }
  MapReader root(root_node, file, "");
  double version = 0;
  root.number("osteon_display", version);
  if (root.ok() && version != 1)
    return badInput(file + ": not an Osteon display config (needs 'osteon_display: 1' and screens)");
  DisplayConfig c;
  std::string stereo = "mono";
  root.text("stereo", stereo);
  if (const auto mode = device::parseStereoMode(stereo))
    c.stereo = *mode;
  else
    root.fail(root.where("stereo") + ": unknown mode '" + stereo + "' (" + device::stereoModeNames() + ")");
  root.range("interpupillary_mm", c.interpupillary_mm, 40, 90);
  root.vec3("head_mm", c.head_mm, false);
  root.range("scene_distance_mm", c.scene_distance_mm, 50, 20000);
  if (root.has("tracker"))
    if (Status s = readTracker(root.child("tracker"), folder, c.tracker); !s) return s.error();
  if (!root.has("windows"))
    c.windows.push_back({});  // one window, 1280 × 800
  else if (Status s = readList(root, "windows", c.windows, readWindow); !s)
    return s.error();
  for (size_t w = 0; w < c.windows.size(); ++w)
    if (c.windows[w].name.empty()) c.windows[w].name = "window" + std::to_string(w);
  auto read_screen = [&](MapReader map, device::ScreenConfig& screen) {
    return readScreen(std::move(map), c.windows, screen);
  };
  if (Status s = readList(root, "screens", c.screens, read_screen); !s) return s.error();
  root.text("overlay_screen", c.overlay_screen);
  if (Status s = root.finish(); !s) return s.error();
  if (Status s = device::validateDisplay(c); !s) return badInput(file + ": " + s.error().message);
  return c;
}

}  // namespace

Expected<DisplayConfig> parseDisplayConfig(const std::string& yaml_text, const std::string& file,
                                           const std::filesystem::path& folder) {
  // The reader checks each node's kind before it looks inside; a yaml-cpp
  // exception left over is still a bad file, never a crash.
  try {
    return readDisplayConfigNodes(yaml_text, file, folder);
  } catch (const YAML::Exception& e) {
    return badInput(file + ":" + std::to_string(e.mark.line + 1) + ": not a valid display config (" + e.msg + ")");
  }
}

Expected<DisplayConfig> readDisplayConfig(const std::filesystem::path& path) {
  auto text = readTextFile(path);
  if (!text) return text.error();
  return parseDisplayConfig(*text, path.string(), path.parent_path());
}

}  // namespace osteon::formats
