#include "device/SimulatedTracker.h"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "common/TextFile.h"

namespace osteon::device {
namespace {

using nlohmann::json;

bool readNumbers(const json& value, size_t count, double* out) {
  if (!value.is_array() || value.size() != count) return false;
  for (size_t i = 0; i < count; ++i) {
    if (!value[i].is_number()) return false;
    out[i] = value[i].get<double>();
  }
  return true;
}

Expected<TrackedPose> readPose(const json& value, const std::string& where) {
  if (!value.is_object()) return badInput(where + " is not an object");
  TrackedPose pose;
  if (!value.contains("position_mm") || !readNumbers(value["position_mm"], 3, pose.position_mm.data()))
    return badInput(where + ": position_mm is not a list of three numbers");
  if (value.contains("rotation")) {
    const json& rows = value["rotation"];
    bool ok = rows.is_array() && rows.size() == 3;
    for (size_t r = 0; ok && r < 3; ++r) ok = readNumbers(rows[r], 3, pose.rotation[r].data());
    if (!ok) return badInput(where + ": rotation is not 3 rows of 3 numbers");
    const Mat3 should_be_identity = transposed(pose.rotation) * pose.rotation;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (std::abs(should_be_identity[i][j] - (i == j)) > 1e-6) return badInput(where + ": rotation is not a rotation");
  }
  return pose;
}

// The rotation taking `a` towards `b` by the fraction s, along the shortest arc.
Mat3 interpolate(const Mat3& a, const Mat3& b, double s) {
  const Mat3 relative = transposed(a) * b;
  const double cos_angle = std::clamp((relative[0][0] + relative[1][1] + relative[2][2] - 1) / 2, -1.0, 1.0);
  const double angle = std::acos(cos_angle);
  if (angle < 1e-12) return a;
  Vec3 axis{relative[2][1] - relative[1][2], relative[0][2] - relative[2][0], relative[1][0] - relative[0][1]};
  if (norm(axis) < 1e-9) {
    // A half turn: R + I has the axis (times 2 its component) in each column; take the longest.
    for (int c = 0; c < 3; ++c) {
      const Vec3 candidate{relative[0][c] + (c == 0), relative[1][c] + (c == 1), relative[2][c] + (c == 2)};
      if (norm(candidate) > norm(axis)) axis = candidate;
    }
  }
  return a * axisAngleRotation(axis, s * angle);
}

std::optional<TrackedPose> between(const std::optional<TrackedPose>& a, const std::optional<TrackedPose>& b, double s) {
  if (!a || !b) return s < 1 ? a : b;
  TrackedPose p;
  p.position_mm = a->position_mm + s * (b->position_mm - a->position_mm);
  p.rotation = interpolate(a->rotation, b->rotation, s);
  return p;
}

}  // namespace

Expected<std::vector<TimelineKey>> parseTimeline(const std::string& json_text, const std::string& file) {
  json root;
  try {
    root = json::parse(json_text);
  } catch (const json::parse_error& e) {
    return badInput(file + ": not valid JSON (byte " + std::to_string(e.byte) + ")");
  }
  if (!root.is_object() || root.value("osteon_timeline", 0) != 1 || !root.contains("keys") || !root["keys"].is_array() ||
      root["keys"].empty())
    return badInput(file + ": not an Osteon timeline (needs \"osteon_timeline\": 1 and a list of keys)");
  std::vector<TimelineKey> keys;
  size_t index = 0;
  for (const json& entry : root["keys"]) {
    const std::string where = file + ": key " + std::to_string(++index);
    if (!entry.is_object() || !entry.contains("t") || !entry["t"].is_number()) return badInput(where + " has no time t");
    TimelineKey key;
    key.t_s = entry["t"].get<double>();
    if (!std::isfinite(key.t_s) || (!keys.empty() && key.t_s <= keys.back().t_s))
      return badInput(where + ": times must increase");
    for (const char* device : {"stylus", "head"}) {
      if (!entry.contains(device)) continue;
      auto pose = readPose(entry[device], where + " " + device);
      if (!pose) return pose.error();
      (std::string(device) == "stylus" ? key.stylus : key.head) = *pose;
    }
    if (entry.contains("big_button")) {
      if (!entry["big_button"].is_number()) return badInput(where + ": big_button is not a number");
      key.big_button = entry["big_button"].get<double>();
      if (key.big_button < 0 || key.big_button > 1) return badInput(where + ": big_button must be within 0 … 1");
    }
    if (entry.contains("small_button")) {
      if (!entry["small_button"].is_boolean()) return badInput(where + ": small_button is not true or false");
      key.small_button = entry["small_button"].get<bool>();
    }
    keys.push_back(std::move(key));
  }
  return keys;
}

Expected<std::vector<TimelineKey>> readTimeline(const std::filesystem::path& path) {
  auto text = readTextFile(path);
  if (!text) return text.error();
  return parseTimeline(*text, path.string());
}

SimulatedTracker::SimulatedTracker(std::vector<TimelineKey> keys, double start_s)
    : keys_(std::move(keys)), start_s_(start_s) {}

DeviceState SimulatedTracker::poll(double now_s) {
  DeviceState state;
  const double t = now_s - start_s_;
  if (keys_.empty() || t < keys_.front().t_s) return state;  // not started: not connected
  state.connected = true;
  state.time_s = t;
  auto next = std::upper_bound(keys_.begin(), keys_.end(), t, [](double v, const TimelineKey& k) { return v < k.t_s; });
  const TimelineKey& a = *(next - 1);
  if (next == keys_.end()) {
    state.stylus = a.stylus;
    state.head = a.head;
    state.big_button = a.big_button;
    state.small_button = a.small_button;
    return state;
  }
  const TimelineKey& b = *next;
  const double s = (t - a.t_s) / (b.t_s - a.t_s);
  state.stylus = between(a.stylus, b.stylus, s);
  state.head = between(a.head, b.head, s);
  state.big_button = a.big_button + s * (b.big_button - a.big_button);
  state.small_button = a.small_button;
  return state;
}

std::string SimulatedTracker::describe() const {
  return "simulated tracker: " + std::to_string(keys_.size()) + " keys over " +
         std::to_string(keys_.empty() ? 0.0 : keys_.back().t_s) + " s";
}

TrackedPose calibrated(const Pose& tracker_to_display, const TrackedPose& in_tracker) {
  return {tracker_to_display.apply(in_tracker.position_mm), tracker_to_display.rotation * in_tracker.rotation};
}

}  // namespace osteon::device
