#pragma once
// The studio's interactive window: the four views (StudioScene), the panels
// (StudioPanels over ImGuiLayer), the mouse and keys (StudioInput) and the
// session's work (StudioController), until the user quits. Every action saves
// the session file, so a killed window loses at most the action under way.

#include <functional>
#include <string>

#include "StudioController.h"
#include "common/Expected.h"
#include "common/TriangleMesh.h"
#include "mesh/BoneMeshing.h"

namespace osteon::studio_app {

struct StudioWindowOptions {
  int width = 1600, height = 1000;  // pixels
  std::string title = "Osteon studio";
  // Called after every frame with the controller and the milliseconds the frame's
  // work took (events, updates, drawing; not the wait before the next); false
  // closes the window. For benchmarks and demos that drive the window themselves.
  std::function<bool(StudioController&, double frame_ms)> after_frame;
  // How the bones are meshed: the 3D view's, and Build models', which waits in the
  // window (drawing, saying so) until the meshes of the labels as they are are made.
  mesh::BoneMeshParams mesh;
  // Where the window leaves those meshes when it closes for Build models.
  std::vector<TriangleMesh>* built_models = nullptr;
};

// Why the window closed: the user quit (Esc, the close button), or asked for
// another view of the session (Build models: the handling view; Seeds in stereo:
// the stereo seed view), after which the caller opens the studio again.
enum class StudioWindowEnd { Closed, BuildModels, StereoSeeds };

// Needs an X display. The controller (its session, view, files, current bone and
// status) outlives the window, so that the user finds the studio as left.
Expected<StudioWindowEnd> runStudioWindow(StudioController& controller, const StudioWindowOptions& options);

}  // namespace osteon::studio_app
