#pragma once
// The studio's Dear ImGui panels, built once a frame: on the right the workflow
// (seeds, bones, segment, view, history, save), along the bottom the status line
// (what the program is doing, and the HU and position under the cursor), and the
// help over the views. Every button has a tooltip.

#include <map>
#include <optional>
#include <string>

#include "SegmentationNotices.h"
#include "StudioController.h"
#include "StudioInput.h"

namespace osteon::studio_app {

inline constexpr int kPanelWidthPx = 340;
inline constexpr int kStatusHeightPx = 28;

// A widget's rectangle in window pixels, from the top left.
struct WidgetRect {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

class StudioPanels {
 public:
  StudioPanels(StudioController& controller, StudioInput& input) : controller_(controller), input_(input) {}
  void build();
  // Where the last build drew a button (by its label) or the new bone's name field
  // ("##newbone"): tests click there with real X events.
  std::optional<WidgetRect> drawnAt(const std::string& id) const;

 private:
  void workflow();
  void seedsAndBones();
  void progressOrSegment();
  void warnings();
  void confidence();
  void correct();
  void mergeBones();
  void buildAndHandle();
  void boneThreshold();
  void boneMargin();
  void viewSettings();
  void history();
  void saving();
  void statusLine();
  void help();
  bool button(const char* label, const char* tip, bool enabled = true);  // and remembers where it drew it
  void remember(const std::string& id);                                  // the last widget's rectangle

  StudioController& controller_;
  StudioInput& input_;
  char new_bone_[64] = "";
  std::string merge_into_;
  std::string save_as_;                         // Save as…'s folder: the work's folder until the user types another
  std::map<std::string, WidgetRect> drawn_at_;  // where the last build drew each remembered widget
  std::optional<int> threshold_hu_;             // the regrow slider's, from the session's bone threshold
  float margin_mm_ = -1;                        // the margin slider's, mm
};

}  // namespace osteon::studio_app
