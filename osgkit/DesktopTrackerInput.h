#pragma once
// The desktop back-end's OSG side: the window's mouse and keys drive a
// device::DesktopTracker (holding G is the big button, N the small button, Alt +
// wheel moves the stylus plane nearer or further).

#include <osg/Camera>
#include <osg/observer_ptr>
#include <osgGA/GUIEventHandler>

#include "device/DesktopTracker.h"

namespace osteon::osgkit {

// Consumes only its own keys. `first_screen` is the camera of the first screen,
// whose coordinates the mouse is taken in wherever it is.
class DesktopTrackerInput : public osgGA::GUIEventHandler {
 public:
  DesktopTrackerInput(device::DesktopTracker& tracker, osg::Camera* first_screen)
      : tracker_(tracker), first_screen_(first_screen) {}
  bool handle(const osgGA::GUIEventAdapter& event, osgGA::GUIActionAdapter& action) override;

 private:
  device::DesktopTracker& tracker_;
  osg::observer_ptr<osg::Camera> first_screen_;
};

}  // namespace osteon::osgkit
