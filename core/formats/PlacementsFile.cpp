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

Expected<std::vector<BonePlacement>> parsePlacements(const std::string& json_text, const std::string& file) {
  return guardedRead(file, [&]() -> Expected<std::vector<BonePlacement>> {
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
    return bones;
  });
}

Expected<std::vector<BonePlacement>> readPlacements(const std::filesystem::path& path) {
  auto text = readTextFile(path);
  if (!text) return text.error();
  return parsePlacements(*text, path.string());
}

std::string formatPlacements(const std::vector<BonePlacement>& bones) {
  json list = json::array();
  for (const BonePlacement& b : bones) {
    const Mat3& r = b.pose.rotation;
    const Vec3& t = b.pose.translation_mm;
    list.push_back(
        {{"name", b.name},
         {"rotation", {{r[0][0], r[0][1], r[0][2]}, {r[1][0], r[1][1], r[1][2]}, {r[2][0], r[2][1], r[2][2]}}},
         {"translation_mm", {t[0], t[1], t[2]}}});
  }
  const json root = {{"osteon_scene", kSceneVersion}, {"frame", "LPS"}, {"units", "mm"}, {"bones", list}};
  return root.dump(2) + "\n";
}

Status writePlacements(const std::vector<BonePlacement>& bones, const std::filesystem::path& path) {
  return writeTextFile(formatPlacements(bones), path);
}

}  // namespace osteon::formats
