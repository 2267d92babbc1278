#include "device/DesktopTracker.h"

#include <algorithm>

#include "device/OffAxisProjection.h"
#include "device/TrackerBackends.h"

namespace osteon::device {

DesktopTracker::DesktopTracker(const DisplayConfig& display)
    : screen_(display.screens.front().corners), head_mm_(display.head_mm), depth_mm_(display.stylusDepth()) {
  state_.connected = true;
  state_.head = Pose{kIdentity3, head_mm_};
}

DeviceState DesktopTracker::poll(double now_s) {
  std::lock_guard<std::mutex> lock(mutex_);
  state_.time_s = now_s;
  // Where the ray from the head through the cursor's point on the screen meets the
  // stylus plane: the tip stays under the cursor from the viewer's eye.
  const Vec3 right = screen_.lower_right - screen_.lower_left, up = screen_.upper_left - screen_.lower_left;
  const Vec3 on_screen = screen_.lower_left + (x_ndc_ + 1) / 2 * right + (y_ndc_ + 1) / 2 * up;
  const double distance = distanceToScreen(screen_, head_mm_);
  const Vec3 tip = head_mm_ + ((distance - depth_mm_) / distance) * (on_screen - head_mm_);
  // Columns: its x, y and z axes. −z runs from the eye through the tip; x stays
  // level with the screen's rows.
  const Vec3 z = normalized(head_mm_ - tip), x = normalized(cross(normalized(up), z)), y = cross(z, x);
  state_.stylus = Pose{Mat3{Vec3{x[0], y[0], z[0]}, Vec3{x[1], y[1], z[1]}, Vec3{x[2], y[2], z[2]}}, tip};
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
  const double distance = distanceToScreen(screen_, head_mm_);
  depth_mm_ = std::clamp(depth_mm_ + mm, -distance, distance * 0.9);
}

namespace detail {
extern const TrackerBackend kDesktopBackend{
    "desktop", nullptr, TrackerArgument::None, "the mouse is the stylus (hold G to grab, N: next bone)",
    [](const DisplayConfig& display, const TimelineReader&) -> Expected<std::unique_ptr<TrackerDevice>> {
      return std::unique_ptr<TrackerDevice>(new DesktopTracker(display));
    }};
}  // namespace detail

}  // namespace osteon::device
