#include "formats/TimelineFile.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "common/TextFile.h"
#include "detail/JsonValues.h"

namespace osteon::formats {
namespace {

using nlohmann::json;

Expected<Pose> readTrackedPose(const json& value, const std::string& where) {
  if (!value.is_object()) return badInput(where + " is not an object");
  Pose pose;
  if (!value.contains("position_mm")) return badInput(where + ": position_mm is not a list of three numbers");
  auto position = readVec3(value["position_mm"], where + ": position_mm");
  if (!position) return position.error();
  pose.translation_mm = *position;
  if (value.contains("rotation")) {
    auto rotation = readRotation(value["rotation"], where);
    if (!rotation) return rotation.error();
    pose.rotation = *rotation;
  }
  return pose;
}

}  // namespace

Expected<std::vector<device::TimelineKey>> parseTimeline(const std::string& json_text, const std::string& file) {
  return guardedRead(file, [&]() -> Expected<std::vector<device::TimelineKey>> {
    auto parsed = parseJson(json_text, file);
    if (!parsed) return parsed.error();
    json& root = *parsed;
    if (!root.is_object() || !root.contains("osteon_timeline") || root["osteon_timeline"] != 1 ||
        !root.contains("keys") || !root["keys"].is_array() || root["keys"].empty())
      return badInput(file + ": not an Osteon timeline (needs \"osteon_timeline\": 1 and a list of keys)");
    std::vector<device::TimelineKey> keys;
    size_t index = 0;
    for (const json& entry : root["keys"]) {
      const std::string where = file + ": key " + std::to_string(++index);
      if (!entry.is_object() || !entry.contains("t") || !entry["t"].is_number())
        return badInput(where + " has no time t");
      device::TimelineKey key;
      key.t_s = entry["t"].get<double>();
      if (!std::isfinite(key.t_s) || (!keys.empty() && key.t_s <= keys.back().t_s))
        return badInput(where + ": times must increase");
      for (const char* device : {"stylus", "head"}) {
        if (!entry.contains(device)) continue;
        auto pose = readTrackedPose(entry[device], where + " " + device);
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
  });
}

Expected<std::vector<device::TimelineKey>> readTimeline(const std::filesystem::path& path) {
  auto text = readTextFile(path);
  if (!text) return text.error();
  return parseTimeline(*text, path.string());
}

}  // namespace osteon::formats
