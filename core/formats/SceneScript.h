#pragma once
// A scene script (.scene.yaml): a scripted scene or lesson for `osteon run`. Where
// the bones come from, the display, how big the scene is shown, named views, named
// placements of the bones, and the steps: poses set or animated, bones shown,
// hidden, highlighted, named or locked, distances shown, captions, waits, checks of
// what the bones' poses are, and screenshots. docs/scenes.md has the
// whole format with an example.
//
//   osteon_scene_script: 1
//   title: Reduce a tibial plateau fracture
//   bones: {phantom: {fracture: true}}        # or {labels: FILE} or {meshes: FOLDER}
//   display: {config: ../displays/cave.yaml, size: 1600x400}
//   scale: {fill: 0.8}                        # or life (the default)
//   start: injury                             # a placement the bones start in
//   views: {front: {from: anterior}}
//   steps:
//     - caption: The lateral fragment has slid down.
//     - pose: {bone: tibia-lateral-fragment, to: truth, seconds: 2}
//     - check: {pose: tibia-lateral-fragment, target: truth, within_mm: 0.5, within_deg: 1}
//     - screenshot: reduced.png
//
// Paths are relative to the script's folder (screenshots: to the run's output
// folder). Parsing checks the file alone; bone names, placements and views are
// checked against the loaded bones by checkSceneScript. Errors name the file, and
// within the steps "step N (action)" and the key at fault.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/Expected.h"
#include "common/Pose.h"

namespace osteon::formats {

inline constexpr const char* kSceneScriptExtension = ".scene.yaml";

struct SceneBonesSource {
  enum class Kind { Labels, Meshes, Phantom };
  Kind kind = Kind::Phantom;
  std::filesystem::path path;  // labels or meshes (absolute, or relative to the current folder)
  // A phantom: the built-in knee's truth labels, meshed. With a fracture the
  // fragments are meshed where they broke off (their truth pose is as segmented)
  // and the placement "injury" holds where the injury moved them.
  bool fracture = false;
  double voxel_mm = 0.9;
};

// What `osteon run`'s display options would say; the command line overrides each.
struct SceneDisplay {
  std::optional<std::filesystem::path> config;
  std::optional<std::string> size, stereo, tracker, screen_mm;
  std::optional<double> distance_mm;
};

struct SceneView {
  std::string from = "anterior";   // anterior, posterior, left, right, superior, inferior
  double turn_deg = 0;             // then turned this far about the head–foot axis
  std::vector<std::string> frame;  // the bones it frames (as placed then); empty: every bone as segmented
  double zoom = 1;                 // > 1 comes closer
};

enum class SceneStepKind {
  Caption,         // text: shown until the next caption ("" clears it)
  View,            // name: one of the script's views
  Show,            // bones
  Hide,            // bones
  Highlight,       // bones (empty: none)
  Names,           // on: each bone's name beside it in 3D
  Ruler,           // on: a 100 mm ruler under the bones (their true size, also when magnified)
  Distance,        // bones: a pair whose distance and nearest points are shown; empty: none
  Lock,            // bones: cannot be picked or moved by the user
  Unlock,          // bones (each must be locked)
  Pose,            // bones (empty: every bone the placement names) to `placement` over `seconds`
  Move,            // bones by `vector` mm over `seconds`
  Rotate,          // bones about `vector` by `degrees` over `seconds`, each about its centre or all about `pivot`
  Wait,            // `seconds`, or until a key / the stylus's small button (`wait_for`)
  Check,           // see SceneCheck
  Screenshot,      // path (in the run's output folder)
  Select,          // bones: the one selected as a click selects it (its nearest neighbour's line); empty: none
  Replay,          // the display's tracker played from 0 to `seconds` at 60 Hz, the stylus acting (timelines)
  SavePlacements,  // path: every bone's pose (and the measurements) as a .scene.json file
};
const char* sceneStepName(SceneStepKind kind);

enum class SceneCheckKind {
  Distance,       // bones[0]–bones[1] within [min_mm, max_mm]
  Overlap,        // the pair overlaps (bones empty: some pair does)
  NoOverlap,      // the pair does not (bones empty: no pair does)
  CrossingPairs,  // the pair's crossing triangle pairs above `above` and/or below `below`
  PoseNear,       // each bone within within_mm and within_deg of placement `target`
};

struct SceneCheck {
  SceneCheckKind kind = SceneCheckKind::NoOverlap;
  std::vector<std::string> bones;
  double min_mm = 0, max_mm = 1e9;
  std::optional<double> above, below;
  std::string target;
  double within_mm = 0.5, within_deg = 1;
};

enum class WaitFor { Time, Key, Button };  // Key: any key that advances; Button: the stylus's small button

struct SceneStep {
  SceneStepKind kind = SceneStepKind::Caption;
  size_t number = 0;           // 1-based, as messages say it
  std::string caption;         // caption: the line shown (empty clears it)
  std::string view;            // view: the script's view to go to
  std::string placement;       // pose: the placement the bones go to
  std::filesystem::path file;  // screenshot, save_placements: the file, in the output folder
  // names: the bones named (`bones`), or every bone when `on` and none is listed.
  std::optional<SceneView> framing;  // view: given in place ({frame: [...], zoom: F}), not by name
  std::vector<std::string> bones;
  bool on = true;  // names
  Vec3 vector{0, 0, 0};
  double degrees = 0, seconds = 0;
  std::optional<Vec3> pivot;  // rotate: about this point (LPS mm) instead of each bone's centre
  WaitFor wait_for = WaitFor::Time;
  SceneCheck check;
  // Pose, move, rotate: the user's part of a lesson. A window leaves it to the user
  // (the next check judges what they did); headless runs do it in their stead.
  bool headless_only = false;

  std::string where() const { return "step " + std::to_string(number) + " (" + sceneStepName(kind) + ")"; }
};

struct SceneScript {
  std::filesystem::path file;  // where it was read from (messages, relative paths)
  std::string title;
  SceneBonesSource bones;
  SceneDisplay display;
  std::optional<double> fill;  // magnified: the bones' bounds fill this fraction of the first screen's smaller side
  std::optional<Vec3> fill_centre_mm;  // and their centre here in display space (default: just before the screen)
  std::string start;                   // a placement the bones start in; empty: as segmented
  bool step_list = true;               // the step list on screen (h toggles it); a demo may start without
  bool table = false;                  // every pair's distance on screen in a window (headless runs: never)
  std::map<std::string, SceneView> views;
  std::map<std::string, std::filesystem::path> placements;  // name → .scene.json file
  std::vector<SceneStep> steps;
};

Expected<SceneScript> parseSceneScript(const std::string& yaml_text, const std::filesystem::path& file);
Expected<SceneScript> readSceneScript(const std::filesystem::path& path);

// What the loaded bones and placements must match: every bone a step names is one
// of `bones`, every placement one of `placements` (the script's files, "segmented",
// and the phantom's), every view one of the script's, and the steps in an order
// that makes sense (an unlock after its lock). Errors: "FILE: step N (action): …".
Status checkSceneScript(const SceneScript& script, const std::vector<std::string>& bones,
                        const std::vector<std::string>& placements);

}  // namespace osteon::formats
