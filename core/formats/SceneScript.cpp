#include "formats/SceneScript.h"

#include <algorithm>
#include <functional>
#include <set>

#include <yaml-cpp/yaml.h>

#include "common/TextFile.h"
#include "detail/YamlMapReader.h"

namespace osteon::formats {
namespace {

using StepKind = SceneStepKind;

constexpr int kSceneScriptVersion = 1;

struct StepName {
  StepKind kind;
  const char* name;
};
constexpr StepName kStepNames[] = {
    {StepKind::Caption, "caption"},
    {StepKind::View, "view"},
    {StepKind::Show, "show"},
    {StepKind::Hide, "hide"},
    {StepKind::Highlight, "highlight"},
    {StepKind::Names, "names"},
    {StepKind::Ruler, "ruler"},
    {StepKind::Distance, "distance"},
    {StepKind::Lock, "lock"},
    {StepKind::Unlock, "unlock"},
    {StepKind::Pose, "pose"},
    {StepKind::Move, "move"},
    {StepKind::Rotate, "rotate"},
    {StepKind::Select, "select"},
    {StepKind::Replay, "replay"},
    {StepKind::SavePlacements, "save_placements"},
    {StepKind::Wait, "wait"},
    {StepKind::Check, "check"},
    {StepKind::Screenshot, "screenshot"},
};

std::string stepNames() {
  std::string names;
  for (const StepName& s : kStepNames) names += (names.empty() ? "" : ", ") + std::string(s.name);
  return names;
}

std::string lineOf(const std::string& file, const YAML::Node& node) {
  const int line = node.Mark().line;
  return file + (line >= 0 ? ":" + std::to_string(line + 1) : "") + ": ";
}

// A bone, a list of bones, or `all_word` (→ empty: every bone, or none).
Expected<std::vector<std::string>> readBones(const YAML::Node& node, const std::string& where,
                                             const std::string& all_word) {
  std::vector<std::string> bones;
  if (node.IsScalar()) {
    const std::string name = node.as<std::string>();
    if (name.empty()) return badInput(where + ": no bone named");
    if (name != all_word) bones.push_back(name);
    return bones;
  }
  if (!node.IsSequence() || node.size() == 0)
    return badInput(where + ": must be a bone, a list of bones" + (all_word.empty() ? "" : " or " + all_word));
  for (const YAML::Node& item : node) {
    if (!item.IsScalar() || item.as<std::string>().empty()) return badInput(where + ": must be a list of bone names");
    bones.push_back(item.as<std::string>());
  }
  return bones;
}

Expected<std::vector<std::string>> readPair(const YAML::Node& node, const std::string& where) {
  auto bones = readBones(node, where, "");
  if (!bones) return bones.error();
  if (bones->size() != 2 || (*bones)[0] == (*bones)[1]) return badInput(where + ": must name two different bones");
  return bones;
}

// The bones of a pose, move or rotate step: `bone` or `bones`, or every bone.
void readMovedBones(MapReader& map, SceneStep& step, bool required) {
  for (const char* key : {"bone", "bones"}) {
    if (!map.has(key)) continue;
    auto bones = readBones(map.take(key), map.where(key), "all");
    if (!bones) return map.fail(bones.error().message);
    step.bones = *bones;
    return;
  }
  if (required) map.fail(map.where("bone") + ": which bone?");
}

// A step's value given as seconds (a replay's, a timed wait's), or `what` it should be.
Expected<double> secondsValue(const YAML::Node& value, const std::string& where, const std::string& what) {
  double seconds = 0;
  try {
    seconds = value.as<double>();
  } catch (const YAML::Exception&) {
    return badInput(where + ": " + what);
  }
  if (!(seconds >= 0 && seconds <= 3600)) return badInput(where + ": seconds must be within 0 … 3600");
  return seconds;
}

void readSeconds(MapReader& map, SceneStep& step) {
  map.range("seconds", step.seconds, 0, 3600);
  map.flag("headless_only", step.headless_only);
}

Status readCheck(MapReader map, const std::string& where, SceneCheck& check) {
  const char* forms[] = {"distance", "overlap", "no_overlap", "crossing_pairs", "pose"};
  int given = 0;
  for (const char* f : forms) given += map.has(f) ? 1 : 0;
  if (map.ok() && given != 1)
    return badInput(where + ": must check one of: distance, overlap, no_overlap, crossing_pairs, pose");
  if (map.has("distance")) {
    check.kind = SceneCheckKind::Distance;
    auto pair = readPair(map.take("distance"), map.where("distance"));
    if (!pair) return pair.error();
    check.bones = *pair;
    map.range("min_mm", check.min_mm, 0, 1e6);
    map.range("max_mm", check.max_mm, 0, 1e6);
    if (map.ok() && !map.has("min_mm") && !map.has("max_mm"))
      map.fail(map.where("max_mm") + ": give min_mm, max_mm or both");
    if (map.ok() && check.min_mm > check.max_mm) map.fail(map.where("min_mm") + ": more than max_mm");
  } else if (map.has("overlap") || map.has("no_overlap")) {
    const std::string key = map.has("overlap") ? "overlap" : "no_overlap";
    check.kind = key == "overlap" ? SceneCheckKind::Overlap : SceneCheckKind::NoOverlap;
    const YAML::Node node = map.take(key);
    auto bones = node.IsScalar() && node.as<std::string>() == "all"
                     ? Expected<std::vector<std::string>>(std::vector<std::string>())
                     : readPair(node, map.where(key));
    if (!bones) return bones.error();
    check.bones = *bones;
  } else if (map.has("crossing_pairs")) {
    check.kind = SceneCheckKind::CrossingPairs;
    auto pair = readPair(map.take("crossing_pairs"), map.where("crossing_pairs"));
    if (!pair) return pair.error();
    check.bones = *pair;
    map.range("above", check.above, 0, 1e9);
    map.range("below", check.below, 0, 1e9);
    if (map.ok() && !check.above && !check.below) map.fail(map.where("below") + ": give below, above or both");
  } else if (map.has("pose")) {
    check.kind = SceneCheckKind::PoseNear;
    auto bones = readBones(map.take("pose"), map.where("pose"), "all");
    if (!bones) return bones.error();
    check.bones = *bones;
    map.text("target", check.target);
    if (map.ok() && check.target.empty()) map.fail(map.where("target") + ": which placement is the target?");
    map.range("within_mm", check.within_mm, 0, 1000);
    map.range("within_deg", check.within_deg, 0, 180);
  }
  return map.finish();
}

// pose, move, rotate: which bones, where to and how long.
Status readMotion(const YAML::Node& value, const std::string& file, SceneStep& step) {
  switch (step.kind) {
    case StepKind::Pose: {
      MapReader map(value, file, step.where());
      readMovedBones(map, step, false);
      map.text("to", step.placement);
      if (map.ok() && step.placement.empty()) map.fail(map.where("to") + ": which placement?");
      readSeconds(map, step);
      return map.finish();
    }
    case StepKind::Move: {
      MapReader map(value, file, step.where());
      readMovedBones(map, step, true);
      map.vec3("by_mm", step.vector, true);
      readSeconds(map, step);
      return map.finish();
    }
    case StepKind::Rotate: {
      MapReader map(value, file, step.where());
      readMovedBones(map, step, true);
      map.vec3("axis", step.vector, true);
      if (map.ok() && norm(step.vector) < 1e-9) map.fail(map.where("axis") + ": must not be zero");
      map.range("degrees", step.degrees, -3600, 3600);
      if (map.has("about_mm")) {
        Vec3 pivot{0, 0, 0};
        map.vec3("about_mm", pivot, true);
        step.pivot = pivot;
      }
      if (map.ok() && !map.has("degrees")) map.fail(map.where("degrees") + ": how far?");
      readSeconds(map, step);
      return map.finish();
    }
    default:
      return internalError("not a motion step");
  }
}

// wait: seconds, key or button.
Status readWait(const YAML::Node& value, const std::string& where, SceneStep& step) {
  if (!value.IsScalar()) return badInput(where + ": must be seconds, key or button");
  const std::string text = value.as<std::string>();
  if (text == "key") {
    step.wait_for = WaitFor::Key;
  } else if (text == "button") {
    step.wait_for = WaitFor::Button;
  } else {
    auto seconds = secondsValue(value, where, "'" + text + "' is not seconds, key or button");
    if (!seconds) return seconds.error();
    step.seconds = *seconds;
  }
  return {};
}

// caption, select, save_placements, view, screenshot: a line of text or a name.
Status readNamedStep(const YAML::Node& value, const std::string& where, SceneStep& step) {
  auto scalar = [&](const std::string& what) -> Expected<std::string> {
    if (!value.IsScalar()) return badInput(where + ": must be " + what);
    return value.as<std::string>();
  };
  switch (step.kind) {
    case StepKind::Caption: {
      if (value.IsNull()) return {};
      auto text = scalar("a line of text");
      if (!text) return text.error();
      step.caption = *text;
      return {};
    }
    case StepKind::Select: {
      if (value.IsScalar() && value.as<std::string>() == "none") return {};
      auto text = scalar("a bone or none");
      if (!text) return text.error();
      step.bones = {*text};
      return {};
    }
    case StepKind::SavePlacements: {
      auto text = scalar("a .scene.json file name");
      if (!text) return text.error();
      if (!endsWith(*text, ".json")) return badInput(where + ": '" + *text + "' is not a .scene.json file name");
      step.file = *text;
      return {};
    }
    case StepKind::View:
    case StepKind::Screenshot: {
      auto text = scalar(step.kind == StepKind::View ? "a view's name" : "a .png file name");
      if (!text) return text.error();
      if (text->empty()) return badInput(where + ": is empty");
      if (step.kind == StepKind::Screenshot && std::filesystem::path(*text).extension() != ".png")
        return badInput(where + ": '" + *text + "' is not a .png file name");
      if (step.kind == StepKind::View)
        step.view = *text;
      else
        step.file = *text;
      return {};
    }
    default:
      return internalError("not a named step");
  }
}

Expected<SceneView> readSceneView(MapReader view);

Status readStep(const YAML::Node& node, const std::string& file, SceneStep& step) {
  const std::string at = lineOf(file, node) + "step " + std::to_string(step.number);
  if (!node.IsMap() || node.size() != 1)
    return badInput(at + ": must be one action and its value (" + stepNames() + ")");
  const std::string action = node.begin()->first.as<std::string>();
  const YAML::Node value = node.begin()->second;
  const auto* found =
      std::find_if(std::begin(kStepNames), std::end(kStepNames), [&](const StepName& s) { return action == s.name; });
  if (found == std::end(kStepNames)) return badInput(at + ": unknown action '" + action + "' (" + stepNames() + ")");
  step.kind = found->kind;
  const std::string where = lineOf(file, value) + step.where();
  auto bones_into = [&](const std::string& all_word) -> Status {
    auto bones = readBones(value, where, all_word);
    if (!bones) return bones.error();
    step.bones = *bones;
    return {};
  };
  switch (step.kind) {
    case StepKind::Replay: {
      auto seconds = secondsValue(value, where, "must be seconds");
      if (!seconds) return seconds.error();
      step.seconds = *seconds;
      return {};
    }
    case StepKind::View:
      if (value.IsMap()) {
        auto view = readSceneView(MapReader(value, file, step.where()));
        if (!view) return view.error();
        step.framing = *view;
        return {};
      }
      [[fallthrough]];
    case StepKind::Caption:
    case StepKind::Select:
    case StepKind::SavePlacements:
    case StepKind::Screenshot:
      return readNamedStep(value, where, step);
    case StepKind::Show:
    case StepKind::Hide:
    case StepKind::Lock:
    case StepKind::Unlock:
      return bones_into("all");
    case StepKind::Highlight:
      return bones_into("none");
    case StepKind::Distance:
      if (value.IsScalar() && value.as<std::string>() == "none") return {};
      if (auto pair = readPair(value, where); !pair)
        return pair.error();
      else
        step.bones = *pair;
      return {};
    case StepKind::Names:
      if (value.IsSequence()) return bones_into("");
      [[fallthrough]];
    case StepKind::Ruler:
      try {
        step.on = value.as<bool>();
        return {};
      } catch (const YAML::Exception&) {
        return badInput(where + ": must be on or off");
      }
    case StepKind::Wait:
      return readWait(value, where, step);
    case StepKind::Pose:
    case StepKind::Move:
    case StepKind::Rotate:
      return readMotion(value, file, step);
    case StepKind::Check:
      return readCheck(MapReader(value, file, step.where()), where, step.check);
  }
  return {};
}

// A view: where from, turned how far, which bones it frames and how close.
Expected<SceneView> readSceneView(MapReader view) {
  SceneView v;
  view.text("from", v.from);
  const char* directions[] = {"anterior", "posterior", "left", "right", "superior", "inferior"};
  if (view.ok() && std::find(std::begin(directions), std::end(directions), v.from) == std::end(directions))
    view.fail(view.where("from") + ": unknown direction '" + v.from +
              "' (anterior, posterior, left, right, superior, inferior)");
  view.range("turn_deg", v.turn_deg, -360, 360);
  view.range("zoom", v.zoom, 0.1, 20);
  if (view.ok() && view.has("frame")) {
    auto bones = readBones(view.take("frame"), view.where("frame"), "all");
    if (!bones) return bones.error();
    v.frame = *bones;
  }
  if (Status s = view.finish(); !s) return s.error();
  return v;
}

// A path the script names, beside the script unless absolute.
using Beside = std::function<std::filesystem::path(const std::string&)>;

// bones: one of labels, meshes or phantom.
Status readBonesSource(MapReader& root, const YAML::Node& root_node, const Beside& beside, SceneScript& script) {
  const std::string& file = root.file();
  if (!root.has("bones") && root.ok()) return badInput(file + ": bones: where do the bones come from?");
  MapReader bones = root.child("bones");
  std::string labels, meshes;
  bones.text("labels", labels);
  bones.text("meshes", meshes);
  const int sources = (labels.empty() ? 0 : 1) + (meshes.empty() ? 0 : 1) + (bones.has("phantom") ? 1 : 0);
  if (bones.ok() && sources != 1)
    bones.fail(lineOf(file, root_node["bones"]) + "bones: give one of labels, meshes or phantom");
  if (!labels.empty()) script.bones = {SceneBonesSource::Kind::Labels, beside(labels)};
  if (!meshes.empty()) script.bones = {SceneBonesSource::Kind::Meshes, beside(meshes)};
  if (bones.has("phantom")) {
    MapReader phantom = bones.child("phantom");
    phantom.flag("fracture", script.bones.fracture);
    phantom.range("voxel_mm", script.bones.voxel_mm, 0.3, 3);
    if (Status s = phantom.finish(); !s) return s.error();
  }
  if (Status s = bones.finish(); !s) return s.error();
  return {};
}

// display: a display config and osteon view's options.
Status readDisplay(MapReader& root, const Beside& beside, SceneScript& script) {
  if (root.has("display")) {
    MapReader display = root.child("display");
    std::string config, text;
    display.text("config", config);
    if (!config.empty()) script.display.config = beside(config);
    for (auto [key, target] : {std::pair<const char*, std::optional<std::string>*>{"size", &script.display.size},
                               {"stereo", &script.display.stereo},
                               {"tracker", &script.display.tracker},
                               {"screen_mm", &script.display.screen_mm}}) {
      if (!display.has(key)) continue;
      display.text(key, text);
      *target = text;
    }
    display.range("distance_mm", script.display.distance_mm, 100, 20000);
    if (Status s = display.finish(); !s) return s.error();
  }
  return {};
}

// scale: life, or the bones' bounds filling a share of the first screen.
Status readScale(MapReader& root, const YAML::Node& root_node, SceneScript& script) {
  if (root.has("scale")) {
    const YAML::Node scale = root_node["scale"];
    if (scale.IsScalar() && scale.as<std::string>() == "life") {
      root.take("scale");
    } else {
      MapReader fill = root.child("scale");
      double f = 0.8;
      fill.range("fill", f, 0.05, 1);
      if (fill.ok() && !fill.has("fill")) fill.fail(fill.where("fill") + ": how much of the display's space?");
      if (fill.has("centre_mm")) {
        Vec3 centre{0, 0, 0};
        fill.vec3("centre_mm", centre, true);
        script.fill_centre_mm = centre;
      }
      if (Status s = fill.finish(); !s) return s.error();
      script.fill = f;
    }
  }
  return {};
}

// views: named cameras; placements: named .scene.json files.
Status readViewsAndPlacements(MapReader& root, const Beside& beside, SceneScript& script) {
  const std::string& file = root.file();
  if (root.has("views")) {
    const YAML::Node views = root.take("views");
    if (!views.IsMap()) return badInput(root.where("views") + ": must be a map of named views");
    for (const auto& item : views) {
      const std::string name = item.first.as<std::string>();
      auto v = readSceneView(MapReader(item.second, file, "views." + name));
      if (!v) return v.error();
      script.views[name] = *v;
    }
  }
  if (root.has("placements")) {
    const YAML::Node placements = root.take("placements");
    if (!placements.IsMap()) return badInput(root.where("placements") + ": must map names to .scene.json files");
    for (const auto& item : placements) {
      if (!item.second.IsScalar())
        return badInput(lineOf(file, item.second) + "placements." + item.first.as<std::string>() + ": must be a file");
      script.placements[item.first.as<std::string>()] = beside(item.second.as<std::string>());
    }
  }
  return {};
}

Expected<SceneScript> readScriptNodes(const std::string& yaml_text, const std::filesystem::path& path) {
  const std::string file = path.string();
  YAML::Node root_node;
  try {
    root_node = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    return badInput(file + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML (" + e.msg + ")");
  }
  if (!root_node.IsMap() || !root_node["osteon_scene_script"])
    return badInput(file + ": not an Osteon scene script (needs 'osteon_scene_script: 1', bones and steps)");
  MapReader root(root_node, file, "");
  SceneScript script;
  script.file = path;
  const std::filesystem::path folder = path.parent_path();
  const Beside beside = [folder](const std::string& p) {
    return std::filesystem::path(p).is_absolute() ? std::filesystem::path(p) : folder / p;
  };
  double version = 0;
  root.number("osteon_scene_script", version);
  if (root.ok() && version != kSceneScriptVersion)
    return badInput(root.where("osteon_scene_script") + ": version " + formatNumber(version) +
                    " is not one this osteon reads (1)");
  root.text("title", script.title);

  if (Status s = readBonesSource(root, root_node, beside, script); !s) return s.error();
  if (Status s = readDisplay(root, beside, script); !s) return s.error();
  if (Status s = readScale(root, root_node, script); !s) return s.error();
  root.text("start", script.start);
  root.flag("step_list", script.step_list);
  root.flag("table", script.table);

  if (Status s = readViewsAndPlacements(root, beside, script); !s) return s.error();

  const YAML::Node steps = root.take("steps");
  if (root.ok() && (!steps || !steps.IsSequence() || steps.size() == 0))
    return badInput(root.where("steps") + ": must be a list of steps, not empty");
  for (size_t i = 0; root.ok() && i < steps.size(); ++i) {
    SceneStep step;
    step.number = i + 1;
    if (Status s = readStep(steps[i], file, step); !s) return s.error();
    if (step.framing) {  // a view given in place is the script's, under the step's name
      step.view = "step " + std::to_string(step.number);
      script.views[step.view] = *step.framing;
    }
    script.steps.push_back(step);
  }
  if (Status s = root.finish(); !s) return s.error();
  return script;
}

}  // namespace

const char* sceneStepName(SceneStepKind kind) {
  for (const StepName& s : kStepNames)
    if (s.kind == kind) return s.name;
  return "?";
}

Expected<SceneScript> parseSceneScript(const std::string& yaml_text, const std::filesystem::path& file) {
  // A yaml-cpp exception the reader did not foresee is still a bad file, never a crash.
  try {
    return readScriptNodes(yaml_text, file);
  } catch (const YAML::Exception& e) {
    return badInput(file.string() + ":" + std::to_string(e.mark.line + 1) + ": not a valid scene script (" + e.msg +
                    ")");
  }
}

Expected<SceneScript> readSceneScript(const std::filesystem::path& path) {
  auto text = readTextFile(path);
  if (!text) return text.error();
  return parseSceneScript(*text, path);
}

Status checkSceneScript(const SceneScript& script, const std::vector<std::string>& bones,
                        const std::vector<std::string>& placements) {
  const std::string file = script.file.string() + ": ";
  auto is_bone = [&](const std::string& b) { return std::count(bones.begin(), bones.end(), b) > 0; };
  auto is_placement = [&](const std::string& p) { return std::count(placements.begin(), placements.end(), p) > 0; };
  if (!script.start.empty() && !is_placement(script.start))
    return badInput(file + "start: no placement named '" + script.start + "' (" + join(placements, ", ") + ")");
  for (const auto& [name, view] : script.views)  // a view given in place is named after its step
    for (const std::string& b : view.frame)
      if (!is_bone(b))
        return badInput(file + (name.rfind("step ", 0) == 0 ? name + " (view)" : "views." + name) +
                        ": frame: no bone named '" + b + "' in this scene (" + join(bones, ", ") + ")");
  std::set<std::string> locked;
  for (const SceneStep& step : script.steps) {
    const std::string where = file + step.where() + ": ";
    const std::vector<std::string>& named = step.kind == SceneStepKind::Check ? step.check.bones : step.bones;
    for (const std::string& b : named)
      if (!is_bone(b)) return badInput(where + "no bone named '" + b + "' in this scene (" + join(bones, ", ") + ")");
    if (step.kind == SceneStepKind::View && !script.views.count(step.view))
      return badInput(where + "no view named '" + step.view + "' in the script's views");
    const std::string& placement = step.kind == SceneStepKind::Pose    ? step.placement
                                   : step.kind == SceneStepKind::Check ? step.check.target
                                                                       : std::string();
    if (!placement.empty() && !is_placement(placement))
      return badInput(where + "no placement named '" + placement + "' (" + join(placements, ", ") + ")");
    const std::vector<std::string> each = step.bones.empty() ? bones : step.bones;
    if (step.kind == SceneStepKind::Lock) locked.insert(each.begin(), each.end());
    if (step.kind == SceneStepKind::Unlock && step.bones.empty()) {
      if (locked.empty()) return badInput(where + "no bone is locked here (a lock step must come before its unlock)");
      locked.clear();
    } else if (step.kind == SceneStepKind::Unlock)
      for (const std::string& b : each) {
        if (!locked.count(b))
          return badInput(where + "'" + b + "' is not locked here (a lock step must come before its unlock)");
        locked.erase(b);
      }
  }
  return {};
}

}  // namespace osteon::formats
