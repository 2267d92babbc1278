#pragma once
// The mouse and keys on the studio's views, whatever the panels do not take:
// every binding is a row of StudioInput::helpRows() (StudioInput.cpp), which the
// help panel shows and the key handler dispatches through.

#include <optional>
#include <string>
#include <vector>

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
  bool quitRequested() const { return quit_ || controller_.buildModelsRequested() || stereo_seeds_; }
  // Whether the user asked to build the bones' models and handle them (M, the
  // panel's button): the window then closes for the handling view.
  bool buildModelsRequested() const { return controller_.buildModelsRequested(); }
  void requestBuildModels() { controller_.requestBuildModels(); }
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

  // A key (with Ctrl or without) and the member it runs (true: the key was taken).
  struct KeyChord {
    int key;  // lower case, as the unmodified key
    bool ctrl;
    bool (StudioInput::*run)(int key, bool shift);
  };
  // One line of the help panel: what to press, what it does (empty: a section's
  // title), and the keys the handler takes for it (none: the mouse's).
  struct HelpRow {
    const char* input;
    const char* does;
    std::vector<KeyChord> chords;
  };
  static const std::vector<HelpRow>& helpRows();

 private:
  bool onKey(int key, bool ctrl, bool shift);
  bool escapeKey(int key, bool shift);
  bool undoKey(int key, bool shift);
  bool redoKey(int key, bool shift);
  bool saveKey(int key, bool shift);
  bool findSeedsKey(int key, bool shift);
  bool segmentKey(int key, bool shift);
  bool confidenceKey(int key, bool shift);
  bool windowPresetKey(int key, bool shift);
  bool helpKey(int key, bool shift);
  bool toolKey(int key, bool shift);
  bool wholeSliceKey(int key, bool shift);
  bool buildModelsKey(int key, bool shift);
  bool stereoSeedsKey(int key, bool shift);
  bool oneBigKey(int key, bool shift);
  bool planesKey(int key, bool shift);
  bool deleteSeedKey(int key, bool shift);
  bool brushKey(int key, bool shift);
  bool sliceKey(int key, bool shift);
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
  bool onScroll(const osgGA::GUIEventAdapter& event, bool ctrl);
  bool onPress(const osgGA::GUIEventAdapter& event, bool shift);
  bool onDragEvent(const osgGA::GUIEventAdapter& event, bool shift);
  bool onRelease(const osgGA::GUIEventAdapter& event, bool ctrl, bool shift, bool alt);
  // Whether the left drag under way is the seeds or cut tool's (not Shift's window/level).
  bool toolDrags(bool shift) const;
  void strokeTo(const PaneHit& hit);
  void endStroke();

  StudioController& controller_;
  StudioScene& scene_;
  const ImGuiLayer& panels_;
  std::string cursor_text_;
  bool quit_ = false, help_ = false, stereo_seeds_ = false;
  bool quit_asked_ = false;  // Esc said the labels are not saved; the next Esc quits
  struct PastClick {
    double time_s, x, y;
  };
  std::optional<PastClick> last_click_;               // the last plain left click, for a double click
  static constexpr double kDoubleClickSeconds = 0.4;  // the desktops' usual interval
  // The press a drag or a click started from; a release within a few pixels is a click.
  bool pressed_ = false, dragged_ = false;
  int button_ = 0;
  double press_x_ = 0, press_y_ = 0, last_x_ = 0, last_y_ = 0;
  PaneHit press_hit_;
  std::optional<Vec3> press_seed_;  // the seeds tool's press on a seed: a drag moves it
  std::vector<Vec3> stroke_;        // the brush stroke under way, LPS mm
};

}  // namespace osteon::studio_app
