#include "osgkit/DesktopTrackerInput.h"

#include "osgkit/MousePointer.h"

namespace osteon::osgkit {
namespace {

using osgGA::GUIEventAdapter;

constexpr double kStylusDepthStepMm = 10;

}  // namespace

bool DesktopTrackerInput::handle(const GUIEventAdapter& event, osgGA::GUIActionAdapter&) {
  switch (event.getEventType()) {
    case GUIEventAdapter::MOVE:
    case GUIEventAdapter::DRAG: {
      const MousePointer pointer = mousePointer(event, first_screen_.get(), first_screen_.get());
      tracker_.moveTo(pointer.x, pointer.y);
      return false;
    }
    case GUIEventAdapter::KEYDOWN:
    case GUIEventAdapter::KEYUP: {
      const bool down = event.getEventType() == GUIEventAdapter::KEYDOWN;
      if (event.getKey() == 'g')
        tracker_.setBigButton(down);
      else if (event.getKey() == 'n')
        tracker_.setSmallButton(down);
      else
        return false;
      return true;
    }
    case GUIEventAdapter::SCROLL:
      if (!(event.getModKeyMask() & GUIEventAdapter::MODKEY_ALT)) return false;
      tracker_.changeDepth(event.getScrollingMotion() == GUIEventAdapter::SCROLL_UP ? kStylusDepthStepMm
                                                                                    : -kStylusDepthStepMm);
      return true;
    default:
      return false;
  }
}

}  // namespace osteon::osgkit
