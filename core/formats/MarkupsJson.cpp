#include "formats/MarkupsJson.h"

#include <algorithm>
#include <set>

#include <nlohmann/json.hpp>

#include "common/Text.h"
#include "common/TextFile.h"
#include "detail/JsonValues.h"

namespace osteon::formats {
namespace {

using nlohmann::json;

// The schema 3D Slicer writes; Slicer uses it to recognise the file's version.
constexpr const char* kMarkupsSchema =
    "https://raw.githubusercontent.com/slicer/slicer/master/Modules/Loadable/Markups/Resources/Schema/"
    "markups-schema-v1.0.3.json#";

// A seed's state travels in its control point's description, which 3D Slicer
// shows and keeps; a point without one is accepted (every file before states).
constexpr const char* kCandidateNote = "osteon:candidate";
constexpr const char* kDiscardedNote = "osteon:discarded";

}  // namespace

Expected<std::vector<BoneSeeds>> parseSeeds(const std::string& json_text, const std::string& file) {
  return guardedRead(file, [&]() -> Expected<std::vector<BoneSeeds>> {
    auto parsed = parseJson(json_text, file);
    if (!parsed) return parsed.error();
    json& root = *parsed;
    if (!root.is_object() || !root.contains("markups") || !root["markups"].is_array())
      return badInput(file + ": not a 3D Slicer Markups file (no 'markups' list)");

    std::vector<BoneSeeds> bones;
    std::set<std::string> names;
    size_t index = 0;
    for (const json& list : root["markups"]) {
      ++index;
      const std::string where = file + ": markup " + std::to_string(index);
      if (!list.is_object()) return badInput(where + " is not an object");
      const std::string type = list.value("type", std::string("Fiducial"));
      if (type != "Fiducial" && type != "PointList") continue;  // curves, planes… are not seeds

      BoneSeeds bone;
      bone.name = trim(list.value("name", std::string()));
      if (bone.name.empty()) return badInput(where + " has no name; the name is the bone's name");
      if (!names.insert(bone.name).second) return badInput(file + ": two point lists are named '" + bone.name + "'");
      const std::string system = toUpper(list.value("coordinateSystem", std::string("LPS")));
      if (system != "LPS" && system != "RAS")
        return badInput(where + " ('" + bone.name + "') has coordinateSystem '" + system + "'; expected LPS or RAS");
      if (list.contains("coordinateUnits") && list["coordinateUnits"] != "mm")
        return badInput(where + " ('" + bone.name + "') has coordinateUnits other than mm");
      if (list.contains("display") && list["display"].contains("color")) {
        auto color = readVec3(list["display"]["color"], where + " display colour");
        if (!color) return color.error();
        bone.color = Rgb{(*color)[0], (*color)[1], (*color)[2]};
      }
      if (list.contains("controlPoints")) {
        if (!list["controlPoints"].is_array()) return badInput(where + " has controlPoints that are not a list");
        size_t p = 0;
        for (const json& point : list["controlPoints"]) {
          ++p;
          const std::string pwhere = where + " ('" + bone.name + "') point " + std::to_string(p);
          if (!point.is_object() || !point.contains("position")) return badInput(pwhere + " has no position");
          auto position = readVec3(point["position"], pwhere + " position");
          if (!position) return position.error();
          if (system == "RAS") (*position) = {-(*position)[0], -(*position)[1], (*position)[2]};
          bone.points_lps_mm.push_back(*position);
          const std::string note = point.contains("description") && point["description"].is_string()
                                       ? point["description"].get<std::string>()
                                       : std::string();
          bone.states.push_back(note == kCandidateNote   ? SeedState::Candidate
                                : note == kDiscardedNote ? SeedState::Discarded
                                                         : SeedState::Accepted);
        }
      }
      if (std::all_of(bone.states.begin(), bone.states.end(), [](SeedState s) { return s == SeedState::Accepted; }))
        bone.states.clear();  // as every file without states reads
      bones.push_back(std::move(bone));
    }
    if (bones.empty()) return badInput(file + ": holds no point lists");
    return bones;
  });
}

Expected<std::vector<BoneSeeds>> readSeeds(const std::filesystem::path& path) {
  auto text = readTextFile(path);
  if (!text) return text.error();
  return parseSeeds(*text, path.string());
}

std::string formatSeeds(const std::vector<BoneSeeds>& seeds) {
  json markups = json::array();
  for (const BoneSeeds& bone : seeds) {
    json points = json::array();
    for (size_t i = 0; i < bone.points_lps_mm.size(); ++i) {
      const Vec3& p = bone.points_lps_mm[i];
      const SeedState state = bone.states.empty() ? SeedState::Accepted : bone.states.at(i);
      json point = {{"id", std::to_string(i + 1)},
                    {"label", bone.name + "-" + std::to_string(i + 1)},
                    {"position", {p[0], p[1], p[2]}},
                    {"selected", state == SeedState::Accepted},
                    {"locked", false},
                    {"visibility", state != SeedState::Discarded},
                    {"positionStatus", "defined"}};
      if (state != SeedState::Accepted)
        point["description"] = state == SeedState::Candidate ? kCandidateNote : kDiscardedNote;
      points.push_back(point);
    }
    json list = {{"type", "Fiducial"}, {"coordinateSystem", "LPS"}, {"coordinateUnits", "mm"}, {"name", bone.name},
                 {"locked", false},    {"labelFormat", "%N-%d"},    {"controlPoints", points}};
    if (bone.color)
      list["display"] = {{"color", {(*bone.color)[0], (*bone.color)[1], (*bone.color)[2]}},
                         {"selectedColor", {(*bone.color)[0], (*bone.color)[1], (*bone.color)[2]}}};
    markups.push_back(list);
  }
  json root = {{"@schema", kMarkupsSchema}, {"markups", markups}};
  return root.dump(2) + "\n";
}

Status writeSeeds(const std::vector<BoneSeeds>& seeds, const std::filesystem::path& path) {
  return writeTextFile(formatSeeds(seeds), path);
}

}  // namespace osteon::formats
