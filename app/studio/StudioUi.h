#pragma once
// The studio window's user interface wired as one: the Dear ImGui layer that builds
// the panels each frame, the input handler (mouse and keys on the views, which
// skips what ImGui takes), and the panels, which need the handler for the help and
// the save. The window adds `imgui` before `input` to its viewer's handlers; tests
// build one without a window to find widgets and send events.

#include <memory>

#include <osg/ref_ptr>

#include "ImGuiLayer.h"
#include "StudioController.h"
#include "StudioInput.h"
#include "StudioPanels.h"
#include "StudioScene.h"

namespace osteon::studio_app {

struct StudioUi {
  StudioUi(StudioController& controller, StudioScene& scene)
      : imgui(new ImGuiLayer([this] {
          if (panels) panels->build();
        })),
        input(new StudioInput(controller, scene, *imgui)),
        panels(std::make_unique<StudioPanels>(controller, *input)) {}
  StudioUi(const StudioUi&) = delete;  // the layer's build calls this one's panels
  StudioUi& operator=(const StudioUi&) = delete;

  osg::ref_ptr<ImGuiLayer> imgui;
  osg::ref_ptr<StudioInput> input;
  std::unique_ptr<StudioPanels> panels;
};

}  // namespace osteon::studio_app
