#pragma once
// The studio's interactive window: the four views (StudioScene), the panels
// (StudioPanels over ImGuiLayer), the mouse and keys (StudioInput) and the
// session's work (StudioController), until the user quits. Every action saves
// the session file, so a killed window loses at most the action under way.

#include <functional>
#include <string>

#include "StudioController.h"
#include "common/Expected.h"

namespace osteon::studio_app {

struct StudioWindowOptions {
  StudioFiles files;
  int width = 1600, height = 1000;  // pixels
  std::string title = "Osteon studio";
  std::string greeting;  // the status line's first words, when given
  // Called after every frame with the controller and the milliseconds the frame's
  // work took (events, updates, drawing; not the wait before the next); false
  // closes the window. For benchmarks and demos that drive the window themselves.
  std::function<bool(StudioController&, double frame_ms)> after_frame;
};

enum class StudioWindowEnd { Closed, BuildModels };

// Needs an X display. Returns when the window is closed or Esc is pressed
// (Closed), or when the user asks to build the models and handle them.
Expected<StudioWindowEnd> runStudioWindow(studio::StudioSession& session, StudioView& view,
                                          const StudioWindowOptions& options);

}  // namespace osteon::studio_app
