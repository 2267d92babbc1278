#include "io/DisplayConfigFile.h"

#include <cmath>
#include <set>

#include <yaml-cpp/yaml.h>

#include "common/TextFile.h"

namespace osteon::io {
namespace {

using device::DisplayConfig;

// Reads one YAML map into targets. Absent keys leave their target as it is; the
// first problem is kept and later reads do nothing; finish() also refuses keys
// nobody read (typos).
class MapReader {
 public:
  MapReader(const YAML::Node& node, std::string file, std::string path)
      : node_(node), file_(std::move(file)), path_(std::move(path)) {
    if (!node_.IsMap()) fail(locate(node_) + (path_.empty() ? "the file" : path_) + ": must be a map of keys");
  }

  bool has(const std::string& key) const { return ok() && node_[key]; }
  // "file:line: path.key"
  std::string where(const std::string& key) const {
    const YAML::Node n = node_[key];
    return locate(n ? n : node_) + (path_.empty() ? key : path_ + "." + key);
  }
  YAML::Node take(const std::string& key) {
    taken_.insert(key);
    const YAML::Node& node = node_;  // the const operator[] never adds the key
    return ok() ? node[key] : YAML::Node();
  }
  MapReader child(const std::string& key) { return MapReader(take(key), file_, path_.empty() ? key : path_ + "." + key); }
  MapReader element(const YAML::Node& list, const std::string& key, size_t i) const {
    return MapReader(list[i], file_, (path_.empty() ? key : path_ + "." + key) + "[" + std::to_string(i) + "]");
  }

  void number(const std::string& key, double& target) {
    const YAML::Node n = take(key);
    if (n) asNumber(n, where(key), target);
  }
  void range(const std::string& key, double& target, double low, double high) {
    number(key, target);
    if (ok() && has(key) && (target < low || target > high))
      fail(where(key) + ": must be within " + formatRange(low, high));
  }
  void integer(const std::string& key, int& target, int low, int high) {
    double value = target;
    number(key, value);
    if (ok() && has(key) && (value != std::floor(value) || value < low || value > high))
      fail(where(key) + ": must be a whole number from " + std::to_string(low) + " to " + std::to_string(high));
    if (ok()) target = static_cast<int>(value);
  }
  void flag(const std::string& key, bool& target) {
    const YAML::Node n = take(key);
    if (!n) return;
    try {
      target = n.as<bool>();
    } catch (const YAML::Exception&) {
      fail(where(key) + ": must be true or false");
    }
  }
  void text(const std::string& key, std::string& target) {
    const YAML::Node n = take(key);
    if (!n) return;
    if (!n.IsScalar()) fail(where(key) + ": must be a plain value");
    else target = n.as<std::string>();
  }
  void numbers(const std::string& key, double* target, size_t count, bool required) {
    const YAML::Node n = take(key);
    if (!ok() || (!n && !required)) return;
    if (!n || !n.IsSequence() || n.size() != count)
      return fail(where(key) + ": must be a list of " + std::to_string(count) + " numbers");
    for (size_t i = 0; i < count; ++i) asNumber(n[i], where(key), target[i]);
  }
  void vec3(const std::string& key, Vec3& target, bool required) { numbers(key, target.data(), 3, required); }
  void rotation(const std::string& key, Mat3& target) {
    const YAML::Node rows = take(key);
    if (!rows) return;
    Mat3 m{};
    const bool shaped = rows.IsSequence() && rows.size() == 3;
    for (size_t r = 0; shaped && r < 3; ++r) {
      if (!rows[r].IsSequence() || rows[r].size() != 3) return fail(where(key) + ": must be 3 rows of 3 numbers");
      for (size_t c = 0; c < 3; ++c) asNumber(rows[r][c], where(key), m[r][c]);
    }
    if (!shaped) return fail(where(key) + ": must be 3 rows of 3 numbers");
    if (ok() && !isRotation(m)) return fail(where(key) + ": not a proper rotation matrix");
    if (ok()) target = m;
  }
  void fail(const std::string& message) {
    if (ok()) error_ = badInput(message);
  }
  bool ok() const { return static_cast<bool>(error_); }
  Status finish() {
    if (!ok()) return error_;
    for (const auto& item : node_) {
      const std::string key = item.first.as<std::string>();
      if (!taken_.count(key)) fail(where(key) + ": unknown key");
    }
    return error_;
  }

 private:
  std::string locate(const YAML::Node& n) const {
    const int line = n.Mark().line;
    return file_ + (line >= 0 ? ":" + std::to_string(line + 1) : "") + ": ";
  }
  static std::string formatRange(double low, double high) {
    auto f = [](double v) {
      std::string s = std::to_string(v);
      s.erase(s.find_last_not_of('0') + 1);
      if (s.back() == '.') s.pop_back();
      return s;
    };
    return f(low) + " … " + f(high);
  }
  void asNumber(const YAML::Node& n, const std::string& where, double& target) {
    if (!ok()) return;
    try {
      const double value = n.as<double>();
      if (std::isfinite(value)) {
        target = value;
        return;
      }
    } catch (const YAML::Exception&) {
    }
    fail(where + ": must be a number");
  }

  YAML::Node node_;
  std::string file_, path_;
  std::set<std::string> taken_;
  Status error_;
};

Status readTracker(MapReader map, const std::filesystem::path& folder, device::TrackerConfig& t) {
  std::string type = "none", timeline;
  map.text("type", type);
  if (map.ok() && !device::parseTrackerKind(type))
    map.fail(map.where("type") + ": unknown tracker '" + type + "' (none, desktop, simulated, dtrack, opentrack)");
  if (map.ok()) t.kind = *device::parseTrackerKind(type);
  map.text("timeline", timeline);
  if (!timeline.empty()) t.timeline = std::filesystem::path(timeline).is_absolute() ? std::filesystem::path(timeline) : folder / timeline;
  int port = t.port;
  map.integer("port", port, 1, 65535);
  t.port = static_cast<uint16_t>(port);
  map.integer("head_body_id", t.head_body_id, 0, 1000);
  map.integer("stylus_flystick_id", t.stylus_flystick_id, 0, 1000);
  map.range("lost_after_s", t.lost_after_s, 0.01, 60);
  if (map.has("stylus_depth_mm")) {
    double depth = 0;
    map.range("stylus_depth_mm", depth, -2000, 2000);
    t.stylus_depth_mm = depth;
  }
  if (map.has("tracker_to_display")) {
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

}  // namespace

Expected<DisplayConfig> parseDisplayConfig(const std::string& yaml_text, const std::string& file,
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
  if (root.ok() && !device::parseStereoMode(stereo))
    root.fail(root.where("stereo") + ": unknown mode '" + stereo + "' (" + device::stereoModeNames() + ")");
  if (root.ok()) c.stereo = *device::parseStereoMode(stereo);
  root.range("interpupillary_mm", c.interpupillary_mm, 40, 90);
  root.vec3("head_mm", c.head_mm, false);
  if (root.has("scene_distance_mm")) {
    double d = 0;
    root.range("scene_distance_mm", d, 50, 20000);
    c.scene_distance_mm = d;
  }
  if (root.has("tracker"))
    if (Status s = readTracker(root.child("tracker"), folder, c.tracker); !s) return s.error();
  if (!root.has("windows")) c.windows.push_back({});  // one window, 1280 × 800
  else if (Status s = readList(root, "windows", c.windows, readWindow); !s) return s.error();
  for (size_t w = 0; w < c.windows.size(); ++w)
    if (c.windows[w].name.empty()) c.windows[w].name = "window" + std::to_string(w);
  auto read_screen = [&](MapReader map, device::ScreenConfig& screen) { return readScreen(std::move(map), c.windows, screen); };
  if (Status s = readList(root, "screens", c.screens, read_screen); !s) return s.error();
  if (Status s = root.finish(); !s) return s.error();
  if (Status s = device::validateDisplay(c); !s) return badInput(file + ": " + s.error().message);
  return c;
}

Expected<DisplayConfig> readDisplayConfig(const std::filesystem::path& path) {
  auto text = readTextFile(path);
  if (!text) return text.error();
  return parseDisplayConfig(*text, path.string(), path.parent_path());
}

}  // namespace osteon::io
