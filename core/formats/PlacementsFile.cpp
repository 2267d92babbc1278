#include "formats/PlacementsFile.h"

#include <set>

#include <nlohmann/json.hpp>

#include "common/TextFile.h"
#include "detail/JsonValues.h"

namespace osteon::formats {
namespace {

using nlohmann::json;

constexpr int kSceneVersion = 1;
}  // namespace

Expected<SceneFileContents> parseSceneFile(const std::string& json_text, const std::string& file) {
  return guardedRead(file, [&]() -> Expected<SceneFileContents> {
    auto parsed = parseJson(json_text, file);
    if (!parsed) return parsed.error();
    json& root = *parsed;
    if (!root.is_object() || !root.contains("osteon_scene") || !root.contains("bones") || !root["bones"].is_array())
      return badInput(file + ": not an Osteon scene file (needs 'osteon_scene' and a 'bones' list)");
    if (root["osteon_scene"] != kSceneVersion)
      return badInput(file + ": scene format version " + root["osteon_scene"].dump() + " is not supported (1)");
    if (root.value("frame", std::string("LPS")) != "LPS" || root.value("units", std::string("mm")) != "mm")
      return badInput(file + ": only frame LPS and units mm are supported");

    std::vector<BonePlacement> bones;
    std::set<std::string> names;
    size_t index = 0;
    for (const json& entry : root["bones"]) {
      const std::string where = file + ": bone " + std::to_string(++index);
      if (!entry.is_object() || !entry.contains("name") || !entry["name"].is_string())
        return badInput(where + " has no name");
      BonePlacement bone;
      bone.name = entry["name"].get<std::string>();
      if (!names.insert(bone.name).second) return badInput(file + ": bone '" + bone.name + "' is placed twice");
      const std::string named = where + " ('" + bone.name + "')";
      if (entry.contains("rotation")) {
        auto rotation = readRotation(entry["rotation"], named);
        if (!rotation) return rotation.error();
        bone.pose.rotation = *rotation;
      }
      if (entry.contains("translation_mm")) {
        auto t = readVec3(entry["translation_mm"], named + ": translation_mm");
        if (!t) return t.error();
        bone.pose.translation_mm = *t;
      }
      bones.push_back(std::move(bone));
    }
    SceneFileContents contents{std::move(bones), {}};
    if (!root.contains("measurements")) return contents;
    if (!root["measurements"].is_array()) return badInput(file + ": measurements is not a list");
    index = 0;
    for (const json& entry : root["measurements"]) {
      const std::string where = file + ": measurement " + std::to_string(++index);
      PointMeasurement m;
      for (const char* end : {"from", "to"}) {
        if (!entry.is_object() || !entry.contains(end) || !entry[end].is_object() || !entry[end].contains("bone") ||
            !entry[end]["bone"].is_string() || !entry[end].contains("at_mm"))
          return badInput(where + ": needs '" + end + "' with a bone and at_mm");
        auto at = readVec3(entry[end]["at_mm"], where + ": " + end + ".at_mm");
        if (!at) return at.error();
        (std::string(end) == "from" ? m.from_bone : m.to_bone) = entry[end]["bone"].get<std::string>();
        (std::string(end) == "from" ? m.from_mm : m.to_mm) = *at;
      }
      if (entry.contains("distance_mm") && entry["distance_mm"].is_number())
        m.distance_mm = entry["distance_mm"].get<double>();
      contents.measurements.push_back(m);
    }
    return contents;
  });
}

Expected<std::vector<BonePlacement>> parsePlacements(const std::string& json_text, const std::string& file) {
  auto contents = parseSceneFile(json_text, file);
  if (!contents) return contents.error();
  return std::move(contents->bones);
}

Expected<SceneFileContents> readSceneFile(const std::filesystem::path& path) {
  auto text = readTextFile(path);
  if (!text) return text.error();
  return parseSceneFile(*text, path.string());
}

Expected<std::vector<BonePlacement>> readPlacements(const std::filesystem::path& path) {
  auto contents = readSceneFile(path);
  if (!contents) return contents.error();
  return std::move(contents->bones);
}

std::string formatPlacements(const std::vector<BonePlacement>& bones) { return formatSceneFile({bones, {}}); }

std::string formatSceneFile(const SceneFileContents& contents) {
  json list = json::array();
  for (const BonePlacement& b : contents.bones) {
    const Mat3& r = b.pose.rotation;
    const Vec3& t = b.pose.translation_mm;
    list.push_back(
        {{"name", b.name},
         {"rotation", {{r[0][0], r[0][1], r[0][2]}, {r[1][0], r[1][1], r[1][2]}, {r[2][0], r[2][1], r[2][2]}}},
         {"translation_mm", {t[0], t[1], t[2]}}});
  }
  json root = {{"osteon_scene", kSceneVersion}, {"frame", "LPS"}, {"units", "mm"}, {"bones", list}};
  if (!contents.measurements.empty()) {
    json measurements = json::array();
    for (const PointMeasurement& m : contents.measurements)
      measurements.push_back({{"from", {{"bone", m.from_bone}, {"at_mm", {m.from_mm[0], m.from_mm[1], m.from_mm[2]}}}},
                              {"to", {{"bone", m.to_bone}, {"at_mm", {m.to_mm[0], m.to_mm[1], m.to_mm[2]}}}},
                              {"distance_mm", m.distance_mm}});
    root["measurements"] = measurements;
  }
  return root.dump(2) + "\n";
}

Status writePlacements(const std::vector<BonePlacement>& bones, const std::filesystem::path& path) {
  return writeSceneFile({bones, {}}, path);
}

Status writeSceneFile(const SceneFileContents& contents, const std::filesystem::path& path) {
  return writeTextFile(formatSceneFile(contents), path);
}

}  // namespace osteon::formats
