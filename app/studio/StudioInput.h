#pragma once
// The mouse and keys on the studio's views, whatever the panels do not take.
//   Slice views: wheel or PgUp/PgDn the next or previous slice; a click moves the
//   crosshair there (the other views follow) or, on a seed, validates it: a
//   candidate is accepted into the current bone, an accepted seed discarded, a
//   discarded one placed again in the current bone; a double click on a seed
//   accepts it with every candidate connected to it slice after slice; Ctrl+click
//   adds a seed; a drag from a seed moves it; a drag elsewhere draws a box whose
//   candidates are accepted (Ctrl+drag: whose seeds are discarded; Alt+drag: whose
//   candidates and accepted seeds all go to the current bone);
//   Shift+drag sets window (across) and level (up and down); right drag zooms,
//   middle drag pans. With the paint or erase tool, a click or a drag is a brush
//   stroke (one undo step) of the current bone; with the piece tool a click gives
//   the connected piece under it to the current bone; with the cut tool a drag
//   cuts the bone under the line's middle in two.
//   3D view: drag turns it.
//   Keys: Ctrl+Z undo, Ctrl+Y (or Ctrl+Shift+Z) redo, Ctrl+S saves labels, seeds
//   and session; F finds seeds, G segments (Shift+G every bone), M builds the models and hands them
//   to the handling view (osteon view's), V opens the stereo seed view, L one big view (the one under the
//   mouse) or the four, A accepts the candidates of the slice
//   under the mouse, D discards its seeds, Delete deletes the seed under the
//   mouse; B and T the bone and soft-tissue windows; S, P, E, I and C the seed,
//   paint, erase, piece and cut tools, [ and ] the brush's size, H the help; Esc
//   cancels the running work, or quits.

#include <optional>
#include <string>

#include <osgGA/GUIEventHandler>

#include "ImGuiLayer.h"
#include "StudioController.h"
#include "StudioScene.h"

namespace osteon::studio_app {

// "HU 1,234 at LPS (12.0, -40.5, 31.2) mm, RAS (-12.0, 40.5, 31.2)"
std::string describePoint(const CtVolume& ct, const Vec3& lps_mm);

class StudioInput : public osgGA::GUIEventHandler {
 public:
  StudioInput(StudioController& controller, StudioScene& scene, const ImGuiLayer& panels);
  bool handle(const osgGA::GUIEventAdapter& event, osgGA::GUIActionAdapter& actions) override;

  // What is under the cursor, for the status line; empty off the slices.
  const std::string& cursorText() const { return cursor_text_; }
  bool quitRequested() const { return quit_ || build_models_ || stereo_seeds_; }
  // Whether the user asked to build the bones' models and handle them (M, the
  // panel's button): the window then closes for the handling view.
  bool buildModelsRequested() const { return build_models_; }
  void requestBuildModels();
  // Whether the user asked for the stereo seed view (V, the panel's button): the
  // window then closes for it.
  bool stereoSeedsRequested() const { return stereo_seeds_; }
  void requestStereoSeeds();
  // The view the mouse was last over alone, filling the views' area, or all four
  // again (L, the panel's button).
  void toggleOneBig();
  bool helpShown() const { return help_; }
  void toggleHelp() { help_ = !help_; }
  // Every seed of the slice the mouse was last over accepted (the candidates,
  // into the current bone) or discarded (A and D, the panel's buttons).
  void wholeSlice(bool accept);

 private:
  bool onKey(int key, bool ctrl, bool shift);
  void onClick(const PaneHit& hit, bool ctrl);
  void onDoubleClick(const PaneHit& hit);
  // A left drag without Shift on a slice view, by tool: the guide while it goes
  // on, the action at its end (release at `to`).
  void dragGuide(const PaneHit& to);
  void endToolDrag(const PaneHit& to, bool ctrl, bool alt);
  // The seed whose marker is under the point of a slice view, if any.
  std::optional<segmentation::SessionSeed> seedUnder(const PaneHit& hit) const;
  // The LPS point of a slice view's image point; none off the slices.
  std::optional<Vec3> lpsOf(const PaneHit& hit) const;

  void onDrag(const PaneHit& at_press, double dx, double dy, int button, bool shift);
  void hover(double x, double y);
  bool brushing() const;
  // Whether the left drag under way is the seeds or cut tool's (not Shift's window/level).
  bool toolDrags(bool shift) const;
  void strokeTo(const PaneHit& hit);
  void endStroke();

  StudioController& controller_;
  StudioScene& scene_;
  const ImGuiLayer& panels_;
  std::string cursor_text_;
  bool quit_ = false, help_ = false, build_models_ = false, stereo_seeds_ = false;
  // The press a drag or a click started from; a release within a few pixels is a click.
  bool pressed_ = false, dragged_ = false;
  int button_ = 0;
  double press_x_ = 0, press_y_ = 0, last_x_ = 0, last_y_ = 0;
  PaneHit press_hit_;
  std::optional<Vec3> press_seed_;  // the seeds tool's press on a seed: a drag moves it
  std::vector<Vec3> stroke_;        // the brush stroke under way, LPS mm
};

}  // namespace osteon::studio_app
