#pragma once
// A scene script's run over the editing model: no OpenSceneGraph and no events.
// It moves the bones through the editor (scripted poses are not the user's undo
// steps), keeps what the scene shows besides poses (SceneLook), animates, waits,
// judges checks on the proximity it is given, and asks for screenshots. A window
// (app/scene) and a headless run drive the same run: each frame update(seconds),
// the user's presses press(), stepping back back().
//
// Steps run in order. A step that takes time (an animated pose, a timed wait)
// finishes when its time has passed; a wait for a key or the stylus's button when
// press() comes; a check that fails holds the run in a window (the user moves the
// bones and presses to be judged again) and is passed over headless. `headless`
// runs take no time: animations end at once, waits are skipped.

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "collision/ProximityEngine.h"
#include "editing/BoneEditor.h"
#include "formats/PlacementsFile.h"
#include "formats/SceneScript.h"

namespace osteon::scene {

// Named placements of the bones: the script's files, "segmented", a phantom's.
using PlacementSets = std::map<std::string, std::vector<formats::BonePlacement>>;

// What the scene shows besides the bones' poses.
struct SceneLook {
  std::vector<bool> visible, highlighted, locked;
  std::vector<bool> named;  // each bone's name shown in 3D
  bool ruler = false;
  std::optional<std::pair<size_t, size_t>> distance;  // the pair whose distance is shown
  std::string caption;
  std::string view;  // the script's view in use; empty: the run's first
};

struct CheckOutcome {
  size_t step_number = 0;
  bool passed = false;
  std::string message;  // "step 9 (check): tibia-lateral-fragment 2.91 mm and 1.52° from 'truth' (asked 0.5 mm, 1°)"
};

// The proximity of the editor's bones as they are placed now.
using ProximityNow = std::function<collision::ProximityReport()>;
// An engine of the editor's bones (in order) as that: its poses set from the editor's, then queried.
ProximityNow proximityFrom(collision::ProximityEngine& engine, const editing::BoneEditor& editor);

// A check's verdict on the bones as placed now.
CheckOutcome judge(const formats::SceneStep& step, const editing::BoneEditor& editor, const ProximityNow& proximity,
                   const PlacementSets& placements);

// How far a bone is from a pose: its centre's distance (mm) and the angle (degrees)
// of the rotation between the two.
std::pair<double, double> poseDifference(const Pose& now, const Pose& target, const Vec3& local_centre);

// "pose tibia-lateral-fragment → truth (2 s)": the step list's line for a step.
std::string stepSummary(const formats::SceneStep& step);

class SceneRun {
 public:
  // The script must have passed formats::checkSceneScript against the editor's
  // bones and `placements`' names. The checks judge what `proximity` reports.
  SceneRun(formats::SceneScript script, PlacementSets placements, editing::BoneEditor& editor, ProximityNow proximity,
           bool headless);

  const formats::SceneScript& script() const { return script_; }
  size_t stepCount() const { return script_.steps.size(); }
  // The step in progress, or stepCount() when the run is over.
  size_t current() const { return current_; }
  bool finished() const { return current_ >= script_.steps.size(); }
  const SceneLook& look() const { return look_; }
  // Grows whenever the look, the current step or a verdict changes (not with
  // poses): what a window redraws its overlay on.
  uint64_t revision() const { return revision_; }

  // Moves time on: starts the next step, moves its animation or wait on, and goes
  // on through every step that finishes without time passing. Returns whether
  // anything changed (a pose, the look, a step).
  bool update(double seconds);
  // The user's press (a key, the stylus's small button): ends a wait for it,
  // finishes an animation, judges a held check again.
  void press(formats::WaitFor what);
  // Back to the start of the step before the current one: its poses and look.
  void back();
  // Waiting for the user (a key or button wait, or a failed check in a window).
  bool waitingForUser() const { return started_ && holding_; }

  // A step only the driver can do (a screenshot, a tracker replay, saving the
  // placements where it writes): it does it with the scene as it is now, then
  // calls driverStepDone(); the run does not go on before.
  const formats::SceneStep* pendingDriverStep() const { return driver_step_ ? &script_.steps[current_] : nullptr; }
  void driverStepDone() { driver_step_ = false; }

  // Each check step's latest verdict, in step order.
  const std::map<size_t, CheckOutcome>& outcomes() const { return outcomes_; }
  std::vector<CheckOutcome> failures() const;

 private:
  struct Snapshot {
    std::vector<Pose> poses;
    SceneLook look;
  };
  struct Animation {
    std::vector<editing::BoneMove> moves;
    double seconds = 0, elapsed = 0;
  };
  std::vector<size_t> bonesOf(const formats::SceneStep& step) const;  // every bone when it names none
  // A pose, move or rotate step's moves of its bones, from their poses now.
  std::vector<editing::BoneMove> movesOf(const formats::SceneStep& step, const std::vector<size_t>& bones) const;
  void start();  // the current step
  void finishStep();
  void restore(const Snapshot& snapshot);
  void judgeCurrent();

  formats::SceneScript script_;
  PlacementSets placements_;
  editing::BoneEditor& editor_;
  ProximityNow proximity_;
  bool headless_;

  SceneLook look_;
  size_t current_ = 0;
  bool started_ = false, holding_ = false;
  double waited_ = 0;
  std::optional<Animation> animation_;
  bool driver_step_ = false;
  uint64_t revision_ = 0;
  std::vector<Snapshot> snapshots_;  // as each step began
  std::map<size_t, CheckOutcome> outcomes_;
};

}  // namespace osteon::scene
