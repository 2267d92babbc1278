#pragma once
// The mouse and keys on the studio's views, whatever the panels do not take.
//   Slice views: wheel or PgUp/PgDn the next or previous slice; a click moves the
//   crosshair there (the other views follow) or, on a seed, validates it: a
//   candidate is accepted into the current bone, an accepted seed discarded, a
//   discarded one placed again in the current bone; Ctrl+click adds a seed;
//   Shift+drag sets window (across) and level (up and down); right drag zooms,
//   middle drag pans. With the paint or erase tool, a click or a drag is a brush
//   stroke (one undo step) of the current bone.
//   3D view: drag turns it.
//   Keys: Ctrl+Z undo, Ctrl+Y (or Ctrl+Shift+Z) redo, Ctrl+S saves labels, seeds
//   and session; F finds seeds, G segments, B and T the bone and soft-tissue
//   windows, S, P and E the seed, paint and erase tools, [ and ] the brush's
//   size, H the help; Esc cancels the running work, or quits.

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
  bool quitRequested() const { return quit_; }
  bool helpShown() const { return help_; }
  void toggleHelp() { help_ = !help_; }
  // Everything the user has, saved beside the CT (Ctrl+S, the panel's Save).
  void saveAll();

 private:
  bool onKey(int key, bool ctrl, bool shift);
  void onClick(const PaneHit& hit, bool ctrl);
  void onDrag(const PaneHit& at_press, double dx, double dy, int button, bool shift);
  void hover(double x, double y);
  bool brushing() const;
  void strokeTo(const PaneHit& hit);
  void endStroke();

  StudioController& controller_;
  StudioScene& scene_;
  const ImGuiLayer& panels_;
  std::string cursor_text_;
  bool quit_ = false, help_ = false;
  // The press a drag or a click started from; a release within a few pixels is a click.
  bool pressed_ = false, dragged_ = false;
  int button_ = 0;
  double press_x_ = 0, press_y_ = 0, last_x_ = 0, last_y_ = 0;
  PaneHit press_hit_;
  std::vector<Vec3> stroke_;  // the brush stroke under way, LPS mm
};

}  // namespace osteon::studio_app
