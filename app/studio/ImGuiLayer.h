#pragma once
// Dear ImGui drawn inside an OSG viewer (single-threaded): the viewer's events go
// to ImGui first (an event handler added before the application's), and a
// drawable in a camera drawn after everything else builds the panels (`build`,
// once a frame, on the viewer's thread) and renders them with ImGui's OpenGL 2
// back-end. The application's handlers skip what ImGui wants (wantsMouse,
// wantsKeyboard): a click on a button never reaches the slice under it.

#include <functional>
#include <memory>

#include <osg/Camera>
#include <osgGA/GUIEventHandler>

#include "ImGuiInputQueue.h"

struct ImGuiContext;

namespace osteon::studio_app {

class ImGuiLayer : public osgGA::GUIEventHandler {
 public:
  explicit ImGuiLayer(std::function<void()> build);
  ~ImGuiLayer() override;

  // The camera that draws the panels; add it to the scene's root, last.
  osg::Camera* camera() { return camera_.get(); }
  bool handle(const osgGA::GUIEventAdapter& event, osgGA::GUIActionAdapter& actions) override;
  bool wantsMouse() const;
  bool wantsKeyboard() const;
  // Whether the panels' font draws this character (the ellipsis, dashes, ×, °, →).
  bool fontHas(unsigned codepoint) const;

 private:
  ImGuiContext* context_ = nullptr;
  osg::ref_ptr<osg::Camera> camera_;
  std::shared_ptr<ImGuiInputQueue> buttons_ = std::make_shared<ImGuiInputQueue>();  // the drawable takes them
};

}  // namespace osteon::studio_app
