#include "formats/StudioScript.h"

#include <algorithm>
#include <cstdio>
#include <set>

#include <nlohmann/json.hpp>

#include "common/TextFile.h"
#include "detail/JsonValues.h"

namespace osteon::formats {
namespace {

using nlohmann::json;
using Kind = StudioActionKind;

constexpr int kScriptVersion = 1;

// Paint's optional keys: the stroke's, and each brush mask's.
std::vector<std::string> paintKeys() {
  std::vector<std::string> keys = {"shape", "axis", "path_lps_mm"};
  for (const labelling::BrushMaskRow& mask : labelling::brushMaskRows()) keys.push_back(mask.key);
  return keys;
}

const std::vector<StudioActionRow>& rows() {
  constexpr unsigned seeds = kGivesABone, labels = kChangesLabels;
  static const std::vector<StudioActionRow> rows = {
      {Kind::FindSeeds, "find_seeds", {}, {}, kRunsLong},
      {Kind::AcceptNear, "accept_near", {"at_lps_mm", "radius_mm", "bone"}, {}, seeds},
      {Kind::DiscardNear, "discard_near", {"at_lps_mm", "radius_mm"}, {}},
      {Kind::AcceptInBox, "accept_in_box", {"at_lps_mm", "to_lps_mm", "bone"}, {}, seeds},
      {Kind::DiscardInBox, "discard_in_box", {"at_lps_mm", "to_lps_mm"}, {}},
      {Kind::AssignInBox, "assign_in_box", {"at_lps_mm", "to_lps_mm", "bone"}, {}, seeds},
      {Kind::AcceptGroup, "accept_group", {"at_lps_mm", "radius_mm", "bone"}, {}, seeds},
      {Kind::MoveSeed, "move_seed", {"at_lps_mm", "radius_mm", "to_lps_mm"}, {}},
      {Kind::DeleteNear, "delete_near", {"at_lps_mm", "radius_mm"}, {}},
      {Kind::AddSeed, "add_seed", {"at_lps_mm", "bone"}, {}, seeds},
      {Kind::OpenSeeds, "open_seeds", {"path"}, {}},
      {Kind::Segment, "segment", {}, {"full"}, kRunsLong | labels},
      {Kind::Confidence, "confidence", {}, {}, kRunsLong},
      {Kind::AddBone, "add_bone", {"bone"}, {"colour"}, labels | kGivesABone},
      {Kind::Paint, "paint", {"at_lps_mm", "radius_mm", "bone"}, paintKeys(), labels | kGivesABone},
      {Kind::Erase, "erase", {"at_lps_mm", "radius_mm"}, {"bone", "shape", "axis", "path_lps_mm"}, labels},
      {Kind::AssignPiece, "assign_piece", {"at_lps_mm", "bone"}, {}, labels | kGivesABone},
      {Kind::Merge, "merge", {"bone", "into"}, {}, labels},
      {Kind::Split, "split", {"bone", "at_lps_mm", "to_lps_mm", "new_bone"}, {"axis"}, labels},
      {Kind::SetThreshold, "set_threshold", {"bone", "lower_hu"}, {}, kRunsLong | labels},
      {Kind::Margin, "margin", {"bone", "margin_mm"}, {}, labels},
      {Kind::Undo, "undo", {}, {}, labels},
      {Kind::Redo, "redo", {}, {}, labels},
      {Kind::SaveLabels, "save_labels", {"path"}, {}, kSaveAction},
      {Kind::SaveSeeds, "save_seeds", {"path"}, {}, kSaveAction},
      {Kind::SaveLog, "save_log", {"path"}, {}, kSaveAction},
      {Kind::SetCrosshair, "set_crosshair", {"at_lps_mm"}, {}, kViewAction},
      {Kind::SetWindow, "set_window", {}, {"window", "level", "preset"}, kViewAction},
      {Kind::SaveSlices, "save_slices", {"path"}, {}, kViewAction},
      {Kind::Screenshot, "screenshot", {"path"}, {}, kViewAction},
  };
  return rows;
}

Expected<std::string> readName(const json& value, const std::string& where) {
  if (!value.is_string() || value.get<std::string>().empty()) return badInput(where + " is not a name");
  return value.get<std::string>();
}

// A brush mask's value: `true` for a flag, [lower, upper] within its limits for a range.
Expected<std::array<int, 2>> readMaskValue(const labelling::BrushMaskRow& mask, const json& value,
                                           const std::string& at) {
  if (mask.value == labelling::MaskValue::Flag) {
    if (value != true) return badInput(at + " is not true (leave it out for off)");
    return std::array<int, 2>{0, 0};
  }
  const int lowest = mask.limits[0], highest = mask.limits[1];
  auto inLimits = [&](const json& v) {
    return v.is_number_integer() && v.get<int64_t>() >= lowest && v.get<int64_t>() <= highest;
  };
  if (!value.is_array() || value.size() != 2 || !inLimits(value[0]) || !inLimits(value[1]) || value[0] > value[1])
    return badInput(at + " is not [lower, upper]: whole numbers of " + mask.unit + " in " + std::to_string(lowest) +
                    " … " + std::to_string(highest) + ", lower first");
  return std::array<int, 2>{value[0].get<int>(), value[1].get<int>()};
}

// The row of the action the step names in "do".
Expected<const StudioActionRow*> rowOfStep(const json& step, const std::string& where_step) {
  if (!step.is_object() || !step.contains("do") || !step["do"].is_string())
    return badInput(where_step + ": no \"do\" naming its action");
  const std::string name = step["do"].get<std::string>();
  const auto found =
      std::find_if(rows().begin(), rows().end(), [&](const StudioActionRow& k) { return name == k.name; });
  if (found == rows().end()) {
    std::string names;
    for (const StudioActionRow& k : rows()) names += (names.empty() ? "" : ", ") + std::string(k.name);
    return badInput(where_step + ": unknown action '" + name + "' (" + names + ")");
  }
  return &*found;
}

// Every key the row needs is there, and no other than it may have.
Status checkKeys(const json& step, const StudioActionRow* found, const std::string& where) {
  for (const std::string& key : found->required)
    if (!step.contains(key)) return badInput(where + ": no '" + key + "'");
  for (const auto& [key, value] : step.items()) {
    (void)value;
    if (key != "do" && std::count(found->required.begin(), found->required.end(), key) == 0 &&
        std::count(found->optional.begin(), found->optional.end(), key) == 0)
      return badInput(where + ": unknown key '" + key + "'");
  }
  if (found->kind == Kind::SetWindow && step.contains("preset") == (step.contains("window") || step.contains("level")))
    return badInput(where + ": give either a preset or a window and a level");
  if (found->kind == Kind::SetWindow && !step.contains("preset") &&
      !(step.contains("window") && step.contains("level")))
    return badInput(where + ": give both a window and a level");
  return {};
}

// One key's value into the action.
Status readKey(const std::string& key, const json& value, const std::string& at, StudioAction& action) {
  if (key == "at_lps_mm" || key == "to_lps_mm") {
    auto p = readVec3(value, at);
    if (!p) return p.error();
    (key == "at_lps_mm" ? action.at_lps_mm : action.to_lps_mm) = *p;
  } else if (key == "path_lps_mm") {
    if (!value.is_array()) return badInput(at + " is not a list of points");
    for (size_t n = 0; n < value.size(); ++n) {
      auto p = readVec3(value[n], at + "[" + std::to_string(n) + "]");
      if (!p) return p.error();
      action.path_lps_mm.push_back(*p);
    }
  } else if (key == "radius_mm") {
    if (!value.is_number() || !(value.get<double>() > 0)) return badInput(at + " is not a positive number");
    action.radius_mm = value.get<double>();
  } else if (key == "bone" || key == "into" || key == "new_bone") {
    auto n = readName(value, at);
    if (!n) return n.error();
    (key == "bone" ? action.bone : key == "into" ? action.into : action.new_bone) = *n;
  } else if (key == "path") {
    auto n = readName(value, at);
    if (!n) return n.error();
    action.path = *n;
  } else if (key == "shape") {
    if (value != "sphere" && value != "disc") return badInput(at + " is not 'sphere' or 'disc'");
    action.disc = value == "disc";
  } else if (key == "axis") {
    if (!value.is_number_integer() || value.get<int64_t>() < 0 || value.get<int64_t>() > 2)
      return badInput(at + " is not 0, 1 or 2");
    action.axis = value.get<int>();
  } else if (key == "full") {
    if (!value.is_boolean()) return badInput(at + " is not true or false");
    action.full = value.get<bool>();
  } else if (key == "lower_hu") {
    if (!value.is_number_integer() || value.get<int64_t>() < -1024 || value.get<int64_t>() > 3071)
      return badInput(at + " is not a whole number of HU in -1024 … 3071");
    action.lower_hu = value.get<int>();
  } else if (const labelling::BrushMaskRow* mask = labelling::brushMaskRow(key)) {
    auto range = readMaskValue(*mask, value, at);
    if (!range) return range.error();
    action.brush_masks[key] = *range;
  } else if (key == "margin_mm") {
    if (!value.is_number() || value.get<double>() == 0 || std::abs(value.get<double>()) > 100)
      return badInput(at + " is not a number of mm in -100 … 100 other than 0");
    action.margin_mm = value.get<double>();
  } else if (key == "window" || key == "level") {
    if (!value.is_number() || (key == "window" && !(value.get<double>() > 0)))
      return badInput(at + (key == "window" ? " is not a positive number" : " is not a number"));
    (key == "window" ? action.window : action.level) = value.get<double>();
  } else if (key == "preset") {
    if (value != "bone" && value != "soft_tissue") return badInput(at + " is not 'bone' or 'soft_tissue'");
    action.preset = value.get<std::string>();
  } else if (key == "colour") {
    auto c = readVec3(value, at);
    if (!c) return c.error();
    for (double v : *c)
      if (v < 0 || v > 1) return badInput(at + " has a channel outside [0, 1]");
    action.colour = Rgb{(*c)[0], (*c)[1], (*c)[2]};
  }
  return {};
}

Expected<StudioAction> readAction(const json& step, const std::string& where_step) {
  auto row = rowOfStep(step, where_step);
  if (!row) return row.error();
  const std::string where = where_step + " (" + (*row)->name + ")";
  if (Status s = checkKeys(step, *row, where); !s) return s.error();
  StudioAction action;
  action.kind = (*row)->kind;
  for (const auto& [key, value] : step.items())
    if (Status s = readKey(key, value, where + ": " + key, action); !s) return s.error();
  return action;
}

Expected<std::vector<StudioAction>> readSteps(const json& steps, const std::string& file) {
  std::vector<StudioAction> actions;
  size_t n = 0;
  for (const json& step : steps) {
    auto action = readAction(step, file + ": step " + std::to_string(++n));
    if (!action) return action.error();
    actions.push_back(*action);
  }
  return actions;
}

}  // namespace

const std::vector<StudioActionRow>& studioActionRows() { return rows(); }

const StudioActionRow& studioActionRow(StudioActionKind kind) {
  return *std::find_if(rows().begin(), rows().end(), [&](const StudioActionRow& r) { return r.kind == kind; });
}

const char* actionName(StudioActionKind kind) { return studioActionRow(kind).name; }

Expected<std::vector<StudioAction>> parseStudioScript(const std::string& json_text, const std::string& file) {
  return guardedRead(file, [&]() -> Expected<std::vector<StudioAction>> {
    auto parsed = parseJson(json_text, file);
    if (!parsed) return parsed.error();
    const json& root = *parsed;
    if (!root.is_object() || !root.contains("osteon_studio_script") || !root.contains("steps") ||
        !root["steps"].is_array())
      return badInput(file + ": not an Osteon studio script (needs 'osteon_studio_script' and a 'steps' list)");
    if (root["osteon_studio_script"] != kScriptVersion)
      return badInput(file + ": studio script version " + root["osteon_studio_script"].dump() +
                      " is not supported (1)");
    return readSteps(root["steps"], file);
  });
}

Expected<std::vector<StudioAction>> readStudioScript(const std::filesystem::path& path) {
  auto text = readTextFile(path);
  if (!text) return text.error();
  return parseStudioScript(*text, path.string());
}

namespace {

json stepsJson(const std::vector<StudioAction>& actions) {
  json steps = json::array();
  for (const StudioAction& a : actions) {
    const StudioActionRow& keys = studioActionRow(a.kind);
    json step = {{"do", keys.name}};
    auto has = [&](const char* key) {
      return std::count(keys.required.begin(), keys.required.end(), key) ||
             std::count(keys.optional.begin(), keys.optional.end(), key);
    };
    if (has("at_lps_mm")) step["at_lps_mm"] = {a.at_lps_mm[0], a.at_lps_mm[1], a.at_lps_mm[2]};
    if (has("to_lps_mm")) step["to_lps_mm"] = {a.to_lps_mm[0], a.to_lps_mm[1], a.to_lps_mm[2]};
    if (has("radius_mm")) step["radius_mm"] = a.radius_mm;
    if (has("bone") && !a.bone.empty()) step["bone"] = a.bone;
    if (has("into")) step["into"] = a.into;
    if (has("new_bone")) step["new_bone"] = a.new_bone;
    if (has("path")) step["path"] = a.path.string();
    if (has("shape")) step["shape"] = a.disc ? "disc" : "sphere";
    if (has("path_lps_mm") && !a.path_lps_mm.empty()) {
      json path = json::array();
      for (const Vec3& q : a.path_lps_mm) path.push_back({q[0], q[1], q[2]});
      step["path_lps_mm"] = path;
    }
    if (has("axis")) step["axis"] = a.axis;
    if (has("lower_hu")) step["lower_hu"] = a.lower_hu;
    if (has("margin_mm")) step["margin_mm"] = a.margin_mm;
    for (const auto& [key, range] : a.brush_masks)
      if (const labelling::BrushMaskRow* mask = labelling::brushMaskRow(key); mask && has(mask->key))
        step[key] = mask->value == labelling::MaskValue::Flag ? json(true) : json{range[0], range[1]};
    if (has("full") && a.full) step["full"] = true;
    if (has("preset") && !a.preset.empty()) step["preset"] = a.preset;
    if (has("window") && a.preset.empty()) step["window"] = a.window, step["level"] = a.level;
    if (has("colour") && a.colour) step["colour"] = {(*a.colour)[0], (*a.colour)[1], (*a.colour)[2]};
    steps.push_back(step);
  }
  return steps;
}

}  // namespace

std::string formatStudioScript(const std::vector<StudioAction>& actions) {
  const json root = {{"osteon_studio_script", kScriptVersion}, {"steps", stepsJson(actions)}};
  return root.dump(2) + "\n";
}

Status writeStudioScript(const std::vector<StudioAction>& actions, const std::filesystem::path& path) {
  return writeTextFile(formatStudioScript(actions), path);
}

namespace {

Expected<StudioViewState> readViewState(const json& view, const std::string& where) {
  if (!view.is_object()) return badInput(where + " is not an object");
  for (const char* key : {"crosshair_lps_mm", "window", "level", "overlay_opacity"})
    if (!view.contains(key)) return badInput(where + " has no '" + key + "'");
  StudioViewState state;
  auto crosshair = readVec3(view["crosshair_lps_mm"], where + " crosshair_lps_mm");
  if (!crosshair) return crosshair.error();
  state.crosshair_lps_mm = *crosshair;
  for (const char* key : {"window", "level", "overlay_opacity"})
    if (!view[key].is_number()) return badInput(where + " " + key + " is not a number");
  state.window = view["window"].get<double>();
  state.level = view["level"].get<double>();
  state.overlay_opacity = view["overlay_opacity"].get<double>();
  if (!(state.window > 0)) return badInput(where + " window is not a positive number");
  if (!(state.overlay_opacity >= 0 && state.overlay_opacity <= 1))
    return badInput(where + " overlay_opacity is not in [0, 1]");
  return state;
}

}  // namespace

Expected<StudioSessionFile> parseStudioSession(const std::string& json_text, const std::string& file) {
  return guardedRead(file, [&]() -> Expected<StudioSessionFile> {
    auto parsed = parseJson(json_text, file);
    if (!parsed) return parsed.error();
    const json& root = *parsed;
    if (!root.is_object() || !root.contains("osteon_studio_session") || !root.contains("ct") ||
        !root.contains("steps") || !root["steps"].is_array())
      return badInput(file + ": not an Osteon studio session (needs 'osteon_studio_session', 'ct' and 'steps')");
    if (root["osteon_studio_session"] != kScriptVersion)
      return badInput(file + ": studio session version " + root["osteon_studio_session"].dump() +
                      " is not supported (1)");
    const json& ct = root["ct"];
    StudioSessionFile session;
    if (!ct.is_object() || !ct.contains("path") || !ct["path"].is_string() || !ct.contains("checksum") ||
        !ct["checksum"].is_string())
      return badInput(file + ": ct needs a path and a checksum");
    session.ct.path = ct["path"].get<std::string>();
    try {
      session.ct.checksum = std::stoull(ct["checksum"].get<std::string>(), nullptr, 16);
    } catch (const std::exception&) {
      return badInput(file + ": ct checksum is not hexadecimal");
    }
    for (const char* key : {"size", "spacing_mm", "origin_lps_mm"}) {
      if (!ct.contains(key)) return badInput(file + ": ct has no '" + key + "'");
      auto v = readVec3(ct[key], file + ": ct " + key);
      if (!v) return v.error();
      if (std::string(key) == "size")
        session.ct.size = {static_cast<int64_t>((*v)[0]), static_cast<int64_t>((*v)[1]), static_cast<int64_t>((*v)[2])};
      else
        (std::string(key) == "spacing_mm" ? session.ct.spacing_mm : session.ct.origin_lps_mm) = *v;
    }
    if (root.contains("view")) {
      auto view = readViewState(root["view"], file + ": view");
      if (!view) return view.error();
      session.view = *view;
    }
    auto steps = readSteps(root["steps"], file);
    if (!steps) return steps.error();
    session.log = std::move(*steps);
    return session;
  });
}

Expected<StudioSessionFile> readStudioSession(const std::filesystem::path& path) {
  auto text = readTextFile(path);
  if (!text) return text.error();
  return parseStudioSession(*text, path.string());
}

Status writeStudioSession(const StudioSessionFile& session, const std::filesystem::path& path) {
  char checksum[17];
  std::snprintf(checksum, sizeof checksum, "%016llx", static_cast<unsigned long long>(session.ct.checksum));
  const CtFingerprint& ct = session.ct;
  json root = {{"osteon_studio_session", kScriptVersion},
               {"ct",
                {{"path", ct.path.string()},
                 {"size", {ct.size[0], ct.size[1], ct.size[2]}},
                 {"spacing_mm", {ct.spacing_mm[0], ct.spacing_mm[1], ct.spacing_mm[2]}},
                 {"origin_lps_mm", {ct.origin_lps_mm[0], ct.origin_lps_mm[1], ct.origin_lps_mm[2]}},
                 {"checksum", checksum}}},
               {"steps", stepsJson(session.log)}};
  if (session.view) {
    const StudioViewState& v = *session.view;
    root["view"] = {{"crosshair_lps_mm", {v.crosshair_lps_mm[0], v.crosshair_lps_mm[1], v.crosshair_lps_mm[2]}},
                    {"window", v.window},
                    {"level", v.level},
                    {"overlay_opacity", v.overlay_opacity}};
  }
  return writeTextFile(root.dump(2) + "\n", path);
}

}  // namespace osteon::formats
