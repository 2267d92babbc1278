#include "DesktopTracker.h"

#include <algorithm>

namespace osteon::viewer {
namespace {

using osgGA::GUIEventAdapter;

constexpr double kWheelStepMm = 10;

}  // namespace

DesktopTracker::DesktopTracker(const DisplayGeometry& geometry, double depth_mm)
    : geometry_(geometry), depth_mm_(depth_mm) {
  state_.connected = true;
  state_.head = Pose{kIdentity3, {0, 0, geometry.viewing_distance_mm}};
}

device::DeviceState DesktopTracker::poll(double now_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  state_.time_s = now_s;
  // Where the ray from the head through the cursor's point on the screen meets the
  // stylus plane: the tip stays under the cursor from the viewer's eye.
  const double sx = x_ndc_ * geometry_.screen_width_mm / 2, sy = y_ndc_ * geometry_.screen_height_mm / 2;
  const double shrink = (geometry_.viewing_distance_mm - depth_mm_) / geometry_.viewing_distance_mm;
  state_.stylus = Pose{kIdentity3, {sx * shrink, sy * shrink, depth_mm_}};
  return state_;
}

void DesktopTracker::moveTo(double x_ndc, double y_ndc) {
  std::lock_guard<std::mutex> lock(mutex_);
  x_ndc_ = std::clamp(x_ndc, -1.0, 1.0);
  y_ndc_ = std::clamp(y_ndc, -1.0, 1.0);
}

void DesktopTracker::setBigButton(bool held) {
  std::lock_guard<std::mutex> lock(mutex_);
  state_.big_button = held ? 1.0 : 0.0;
}

void DesktopTracker::setSmallButton(bool down) {
  std::lock_guard<std::mutex> lock(mutex_);
  state_.small_button = down;
}

void DesktopTracker::changeDepth(double mm) {
  std::lock_guard<std::mutex> lock(mutex_);
  depth_mm_ = std::clamp(depth_mm_ + mm, -geometry_.viewing_distance_mm, geometry_.viewing_distance_mm * 0.9);
}

bool DesktopTrackerInput::handle(const GUIEventAdapter& event, osgGA::GUIActionAdapter&) {
  switch (event.getEventType()) {
    case GUIEventAdapter::MOVE:
    case GUIEventAdapter::DRAG:
      tracker_.moveTo(event.getXnormalized(), event.getYnormalized());
      return false;
    case GUIEventAdapter::KEYDOWN:
    case GUIEventAdapter::KEYUP: {
      const bool down = event.getEventType() == GUIEventAdapter::KEYDOWN;
      if (event.getKey() == 'g') tracker_.setBigButton(down);
      else if (event.getKey() == 'n') tracker_.setSmallButton(down);
      else return false;
      return true;
    }
    case GUIEventAdapter::SCROLL:
      if (!(event.getModKeyMask() & GUIEventAdapter::MODKEY_ALT)) return false;
      tracker_.changeDepth(event.getScrollingMotion() == GUIEventAdapter::SCROLL_UP ? kWheelStepMm : -kWheelStepMm);
      return true;
    default:
      return false;
  }
}

}  // namespace osteon::viewer
