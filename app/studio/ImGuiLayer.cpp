#include "ImGuiLayer.h"

#include <algorithm>
#include <filesystem>

#include <backends/imgui_impl_opengl2.h>
#include <imgui.h>
#include <osg/GLExtensions>
#include <osg/State>
#include <osg/Timer>

#include "EventPixels.h"

namespace osteon::studio_app {
namespace {

using osgGA::GUIEventAdapter;

// ImGui 1.86 takes keys as indices into io.KeysDown[512]: characters as
// themselves, the named keys it needs past them.
constexpr int kNamedKeys = 256;

int keyIndex(int osg_key) {
  switch (osg_key) {
    case GUIEventAdapter::KEY_Tab:
      return kNamedKeys + ImGuiKey_Tab;
    case GUIEventAdapter::KEY_Left:
      return kNamedKeys + ImGuiKey_LeftArrow;
    case GUIEventAdapter::KEY_Right:
      return kNamedKeys + ImGuiKey_RightArrow;
    case GUIEventAdapter::KEY_Up:
      return kNamedKeys + ImGuiKey_UpArrow;
    case GUIEventAdapter::KEY_Down:
      return kNamedKeys + ImGuiKey_DownArrow;
    case GUIEventAdapter::KEY_Page_Up:
      return kNamedKeys + ImGuiKey_PageUp;
    case GUIEventAdapter::KEY_Page_Down:
      return kNamedKeys + ImGuiKey_PageDown;
    case GUIEventAdapter::KEY_Home:
      return kNamedKeys + ImGuiKey_Home;
    case GUIEventAdapter::KEY_End:
      return kNamedKeys + ImGuiKey_End;
    case GUIEventAdapter::KEY_Insert:
      return kNamedKeys + ImGuiKey_Insert;
    case GUIEventAdapter::KEY_Delete:
      return kNamedKeys + ImGuiKey_Delete;
    case GUIEventAdapter::KEY_BackSpace:
      return kNamedKeys + ImGuiKey_Backspace;
    case GUIEventAdapter::KEY_Return:
      return kNamedKeys + ImGuiKey_Enter;
    case GUIEventAdapter::KEY_KP_Enter:
      return kNamedKeys + ImGuiKey_KeyPadEnter;
    case GUIEventAdapter::KEY_Escape:
      return kNamedKeys + ImGuiKey_Escape;
    default:
      break;
  }
  return osg_key > 0 && osg_key < kNamedKeys ? osg_key : -1;
}

void mapKeys(ImGuiIO& io) {
  for (int key = 0; key < ImGuiKey_COUNT; ++key) io.KeyMap[key] = kNamedKeys + key;
  io.KeyMap[ImGuiKey_Space] = ' ';
  io.KeyMap[ImGuiKey_A] = 'a';
  io.KeyMap[ImGuiKey_C] = 'c';
  io.KeyMap[ImGuiKey_V] = 'v';
  io.KeyMap[ImGuiKey_X] = 'x';
  io.KeyMap[ImGuiKey_Y] = 'y';
  io.KeyMap[ImGuiKey_Z] = 'z';
}

int mouseButton(int osg_button) {
  switch (osg_button) {
    case GUIEventAdapter::LEFT_MOUSE_BUTTON:
      return 0;
    case GUIEventAdapter::RIGHT_MOUSE_BUTTON:
      return 1;
    case GUIEventAdapter::MIDDLE_MOUSE_BUTTON:
      return 2;
    default:
      return -1;
  }
}

// Builds and renders the panels where OSG draws it: after the views, with the
// OpenGL state OSG left put back to what the OpenGL 2 back-end expects (no
// program, no buffer objects), and OSG told afterwards that its state is unknown.
// The panels' characters: Latin-1 and the few the program's texts use beyond it
// (the ellipsis of "segment…", dashes, ×, °, arrows, ≥ and ≤). The ranges stay alive
// for the font atlas.
const ImWchar* panelGlyphs() {
  static ImVector<ImWchar> ranges = [] {
    ImFontGlyphRangesBuilder builder;
    builder.AddRanges(ImGui::GetIO().Fonts->GetGlyphRangesDefault());
    builder.AddText("…–—×°→←↑↓≥≤±·");
    ImVector<ImWchar> built;
    builder.BuildRanges(&built);
    return built;
  }();
  return ranges.Data;
}

// ImGui's time step: the seconds since the last frame (at least 0.1 ms), the clock
// set to now.
float secondsSince(double& last_frame_s) {
  const double now = osg::Timer::instance()->time_s();
  const float step = last_frame_s > 0 ? static_cast<float>(std::max(1e-4, now - last_frame_s)) : 1.0f / 60;
  last_frame_s = now;
  return step;
}

class ImGuiDrawable : public osg::Drawable {
 public:
  ImGuiDrawable(ImGuiContext* context, std::shared_ptr<double> last_frame_s, std::function<void()> build)
      : context_(context), last_frame_s_(std::move(last_frame_s)), build_(std::move(build)) {
    setUseDisplayList(false);
    setUseVertexBufferObjects(false);
    setDataVariance(osg::Object::DYNAMIC);
    setCullingActive(false);
  }

  ~ImGuiDrawable() override {
    if (initialised_) {
      ImGui::SetCurrentContext(context_);
      ImGui_ImplOpenGL2_Shutdown();
    }
  }

  osg::BoundingBox computeBoundingBox() const override { return {-1, -1, -1, 1, 1, 1}; }

  void drawImplementation(osg::RenderInfo& info) const override {
    ImGui::SetCurrentContext(context_);
    if (!initialised_) initialised_ = ImGui_ImplOpenGL2_Init();

    ImGuiIO& io = ImGui::GetIO();
    const osg::Viewport* viewport = info.getCurrentCamera()->getViewport();
    if (!viewport) return;
    io.DisplaySize = ImVec2(static_cast<float>(viewport->width()), static_cast<float>(viewport->height()));
    io.DeltaTime = secondsSince(*last_frame_s_);

    osg::State* state = info.getState();
    state->disableAllVertexArrays();
    state->unbindVertexBufferObject();
    state->unbindElementBufferObject();
    if (osg::GLExtensions* gl = state->get<osg::GLExtensions>(); gl && gl->isGlslSupported) gl->glUseProgram(0);
    state->setLastAppliedProgramObject(nullptr);
    state->setActiveTextureUnit(0);
    state->setClientActiveTextureUnit(0);

    ImGui_ImplOpenGL2_NewFrame();
    ImGui::NewFrame();
    build_();
    ImGui::Render();
    ImGui_ImplOpenGL2_RenderDrawData(ImGui::GetDrawData());

    state->dirtyAllModes();
    state->dirtyAllAttributes();
    state->dirtyAllVertexArrays();
  }

 private:
  ImGuiContext* context_;
  std::shared_ptr<double> last_frame_s_;
  std::function<void()> build_;
  mutable bool initialised_ = false;
};

}  // namespace

ImGuiLayer::ImGuiLayer(std::function<void()> build) : build_(build) {
  ImGuiContext* previous = ImGui::GetCurrentContext();
  context_ = ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // the layout is the program's, not a file's in the working folder
  mapKeys(io);
  const char* dejavu = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
  if (std::filesystem::exists(dejavu)) io.Fonts->AddFontFromFileTTF(dejavu, 15.0f, nullptr, panelGlyphs());
  io.Fonts->Build();
  ImGui::StyleColorsDark();
  ImGui::GetStyle().WindowRounding = 0;
  ImGui::SetCurrentContext(previous ? previous : context_);

  camera_ = new osg::Camera;
  camera_->setReferenceFrame(osg::Transform::ABSOLUTE_RF);
  camera_->setRenderOrder(osg::Camera::POST_RENDER, 1000);  // after every view
  camera_->setClearMask(0);
  camera_->setAllowEventFocus(false);
  camera_->setProjectionMatrixAsOrtho2D(-1, 1, -1, 1);
  camera_->setViewMatrix(osg::Matrix::identity());
  camera_->setCullingActive(false);
  camera_->addChild(new ImGuiDrawable(context_, last_frame_s_, std::move(build)));
}

ImGuiLayer::~ImGuiLayer() {
  camera_->removeChildren(0, camera_->getNumChildren());  // the back-end shuts down first
  ImGui::DestroyContext(context_);
}

void ImGuiLayer::frameWithoutDrawing() {
  ImGuiIO& io = ImGui::GetIO();
  io.DeltaTime = secondsSince(*last_frame_s_);
  ImGui::NewFrame();
  build_();
  ImGui::EndFrame();
}

void ImGuiLayer::layOut(float width, float height) {
  ImGuiContext* previous = ImGui::GetCurrentContext();
  ImGui::SetCurrentContext(context_);
  ImGui::GetIO().DisplaySize = ImVec2(width, height);
  frameWithoutDrawing();
  ImGui::SetCurrentContext(previous ? previous : context_);
}

bool ImGuiLayer::fontHas(unsigned codepoint) const {
  ImGui::SetCurrentContext(context_);
  const ImFont* font = ImGui::GetIO().Fonts->Fonts.empty() ? nullptr : ImGui::GetIO().Fonts->Fonts[0];
  return font && font->FindGlyphNoFallback(static_cast<ImWchar>(codepoint)) != nullptr;
}

bool ImGuiLayer::wantsMouse() const {
  ImGui::SetCurrentContext(context_);
  return ImGui::GetIO().WantCaptureMouse;
}

bool ImGuiLayer::wantsKeyboard() const {
  ImGui::SetCurrentContext(context_);
  return ImGui::GetIO().WantCaptureKeyboard;
}

bool ImGuiLayer::handle(const GUIEventAdapter& event, osgGA::GUIActionAdapter& /*actions*/) {
  ImGui::SetCurrentContext(context_);
  ImGuiIO& io = ImGui::GetIO();
  const int modifiers = event.getModKeyMask();
  io.KeyCtrl = (modifiers & GUIEventAdapter::MODKEY_CTRL) != 0;
  io.KeyShift = (modifiers & GUIEventAdapter::MODKEY_SHIFT) != 0;
  io.KeyAlt = (modifiers & GUIEventAdapter::MODKEY_ALT) != 0;
  auto mouseAt = [&] {  // ImGui counts rows from the top
    const auto [x, y] = windowPixelOf(event);
    io.MousePos = ImVec2(static_cast<float>(x), static_cast<float>(event.getWindowHeight() - y));
  };
  switch (event.getEventType()) {
    case GUIEventAdapter::MOVE:
    case GUIEventAdapter::DRAG:
      mouseAt();
      return io.WantCaptureMouse;
    case GUIEventAdapter::PUSH:
    case GUIEventAdapter::RELEASE: {
      mouseAt();
      const int button = mouseButton(event.getButton());
      if (button < 0) return io.WantCaptureMouse;
      io.MouseDown[button] = event.getEventType() == GUIEventAdapter::PUSH;
      if (io.DisplaySize.x > 0) frameWithoutDrawing();  // once the window has been drawn: its size is known
      return io.WantCaptureMouse;
    }
    case GUIEventAdapter::SCROLL:
      mouseAt();
      io.MouseWheel += event.getScrollingMotion() == GUIEventAdapter::SCROLL_UP     ? 1.0f
                       : event.getScrollingMotion() == GUIEventAdapter::SCROLL_DOWN ? -1.0f
                                                                                    : 0.0f;
      return io.WantCaptureMouse;
    case GUIEventAdapter::KEYDOWN:
    case GUIEventAdapter::KEYUP: {
      const bool down = event.getEventType() == GUIEventAdapter::KEYDOWN;
      const int key = keyIndex(event.getUnmodifiedKey());
      if (key >= 0) io.KeysDown[key] = down;
      const int character = event.getKey();
      if (down && character >= 32 && character < 127 && !io.KeyCtrl)
        io.AddInputCharacter(static_cast<unsigned>(character));
      return io.WantCaptureKeyboard;
    }
    default:
      return false;
  }
}

}  // namespace osteon::studio_app
