#include "io/SceneFile.h"

#include <cmath>
#include <set>

#include <nlohmann/json.hpp>

#include "common/TextFile.h"

namespace osteon::io {
namespace {

using nlohmann::json;

constexpr int kSceneVersion = 1;
constexpr double kRotationTolerance = 1e-6;

bool readNumbers(const json& value, size_t count, double* out) {
  if (!value.is_array() || value.size() != count) return false;
  for (size_t i = 0; i < count; ++i) {
    if (!value[i].is_number()) return false;
    out[i] = value[i].get<double>();
  }
  return true;
}

bool isRotation(const Mat3& r) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (std::abs(dot(r[i], r[j]) - (i == j ? 1.0 : 0.0)) > kRotationTolerance) return false;
  return std::abs(dot(r[0], cross(r[1], r[2])) - 1.0) < kRotationTolerance;
}

}  // namespace

Expected<std::vector<BonePlacement>> parseScene(const std::string& json_text, const std::string& file) {
  json root;
  try {
    root = json::parse(json_text);
  } catch (const json::parse_error& e) {
    return badInput(file + ": not valid JSON (byte " + std::to_string(e.byte) + ")");
  }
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
      const json& rows = entry["rotation"];
      bool ok = rows.is_array() && rows.size() == 3;
      for (size_t r = 0; ok && r < 3; ++r) ok = readNumbers(rows[r], 3, bone.pose.rotation[r].data());
      if (!ok) return badInput(named + ": rotation is not 3 rows of 3 numbers");
      if (!isRotation(bone.pose.rotation)) return badInput(named + ": rotation is not a proper rotation matrix");
    }
    if (entry.contains("translation_mm") && !readNumbers(entry["translation_mm"], 3, bone.pose.translation_mm.data()))
      return badInput(named + ": translation_mm is not a list of three numbers");
    for (double t : bone.pose.translation_mm)
      if (!std::isfinite(t)) return badInput(named + ": translation_mm is not finite");
    bones.push_back(std::move(bone));
  }
  return bones;
}

Expected<std::vector<BonePlacement>> readScene(const std::filesystem::path& path) {
  auto text = readTextFile(path);
  if (!text) return text.error();
  return parseScene(*text, path.string());
}

std::string formatScene(const std::vector<BonePlacement>& bones) {
  json list = json::array();
  for (const BonePlacement& b : bones) {
    const Mat3& r = b.pose.rotation;
    const Vec3& t = b.pose.translation_mm;
    list.push_back({{"name", b.name},
                    {"rotation", {{r[0][0], r[0][1], r[0][2]}, {r[1][0], r[1][1], r[1][2]}, {r[2][0], r[2][1], r[2][2]}}},
                    {"translation_mm", {t[0], t[1], t[2]}}});
  }
  const json root = {{"osteon_scene", kSceneVersion}, {"frame", "LPS"}, {"units", "mm"}, {"bones", list}};
  return root.dump(2) + "\n";
}

Status writeScene(const std::vector<BonePlacement>& bones, const std::filesystem::path& path) {
  return writeTextFile(formatScene(bones), path);
}

}  // namespace osteon::io
