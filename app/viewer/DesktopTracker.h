#pragma once
// The desktop back-end: the mouse and keys stand in for the stylus when there is
// no tracker. The stylus tip follows the cursor on a plane stylusDepth() in front
// of the first screen, pointing away from the eye, so its ray meets what lies
// under the cursor; holding G is the big button (full
// pressure), N the small button; Alt + wheel moves the plane nearer or further.
// The head stays at the config's head_mm.

#include <mutex>

#include <osg/Camera>
#include <osg/observer_ptr>
#include <osgGA/GUIEventHandler>

#include "HeadTrackedDisplay.h"

namespace osteon::viewer {

class DesktopTracker : public device::TrackerDevice {
 public:
  explicit DesktopTracker(const device::DisplayConfig& display);
  device::DeviceState poll(double now_s) override;
  std::string describe() const override { return "desktop stylus (mouse; hold G to grab, N: next bone)"; }

  // The cursor in normalised device coordinates of the first screen's viewport.
  void moveTo(double x_ndc, double y_ndc);
  void setBigButton(bool held);
  void setSmallButton(bool down);
  void changeDepth(double mm);

 private:
  device::ScreenRect screen_;
  Vec3 head_mm_;
  mutable std::mutex mutex_;
  device::DeviceState state_;
  double x_ndc_ = 0, y_ndc_ = 0, depth_mm_;
};

// Feeds a DesktopTracker from the window's events; consumes only its own keys.
// `first_screen` is the camera of the first screen, whose coordinates the mouse is
// taken in wherever it is.
class DesktopTrackerInput : public osgGA::GUIEventHandler {
 public:
  DesktopTrackerInput(DesktopTracker& tracker, osg::Camera* first_screen)
      : tracker_(tracker), first_screen_(first_screen) {}
  bool handle(const osgGA::GUIEventAdapter& event, osgGA::GUIActionAdapter& action) override;

 private:
  DesktopTracker& tracker_;
  osg::observer_ptr<osg::Camera> first_screen_;
};

}  // namespace osteon::viewer
