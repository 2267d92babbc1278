#pragma once
// Dear ImGui drawn inside an OSG viewer (single-threaded): the viewer's events go
// to ImGui first (an event handler added before the application's), and a
// drawable in a camera drawn after everything else builds the panels (`build`,
// once a frame, on the viewer's thread) and renders them with ImGui's OpenGL 2
// back-end. The application's handlers skip what ImGui wants (wantsMouse,
// wantsKeyboard): a click on a button never reaches the slice under it.
//
// ImGui 1.86 reads the mouse once a frame, so a press and its release between two
// frames (a 20 ms click), or a release followed at once by a move elsewhere, were
// lost. Each button event is therefore given to ImGui in a frame of its own, laid
// out and not drawn, as it arrives: the click lands on what is under it, and what
// ImGui wants is known for the very next event (a press on a slice right after a
// click on a button reaches the slice).

#include <functional>
#include <memory>

#include <osg/Camera>
#include <osgGA/GUIEventHandler>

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
  // One frame of `build` in a window of this size, laid out and not drawn (no
  // OpenGL needed): where it puts each widget, for tests that click there.
  void layOut(float width, float height);

 private:
  ImGuiContext* context_ = nullptr;
  osg::ref_ptr<osg::Camera> camera_;
  void frameWithoutDrawing();  // build_ once in the context, its input applied; nothing drawn

  std::function<void()> build_;
  std::shared_ptr<double> last_frame_s_ = std::make_shared<double>(0);  // of any frame, drawn or not
};

}  // namespace osteon::studio_app
