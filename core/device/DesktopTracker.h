#pragma once
// The desktop back-end: the mouse and keys stand in for the stylus when there is
// no tracker. The stylus tip follows the cursor on a plane stylusDepth() in front
// of the first screen, pointing away from the eye, so its ray meets what lies
// under the cursor; the big button is full pressure while held, the small button
// as pressed; the plane moves nearer or further in steps. The head stays at the
// config's head_mm. The window's events reach it through the OSG side's
// DesktopTrackerInput (osgkit); every member may be called from any thread.

#include <mutex>
#include <string>

#include "device/DisplayConfig.h"
#include "device/OffAxisProjection.h"
#include "device/TrackerDevice.h"

namespace osteon::device {

class DesktopTracker : public TrackerDevice {
 public:
  explicit DesktopTracker(const DisplayConfig& display);
  DeviceState poll(double now_s) override;
  std::string describe() const override { return "desktop stylus (mouse; hold G to grab, N: next bone)"; }

  // The cursor in normalised device coordinates of the first screen's viewport.
  void moveTo(double x_ndc, double y_ndc);
  void setBigButton(bool held);
  void setSmallButton(bool down);
  void changeDepth(double mm);

 private:
  ScreenRect screen_;
  Vec3 head_mm_;
  mutable std::mutex mutex_;
  DeviceState state_;
  double x_ndc_ = 0, y_ndc_ = 0, depth_mm_;
};

}  // namespace osteon::device
