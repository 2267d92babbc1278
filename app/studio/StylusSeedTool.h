#pragma once
// The tracked stylus in the stereo seed view. Its tip carries a small sphere,
// green while the tip is on a slice plane (a seed would go there), grey off the
// planes. A press of the big button places a seed at the tip on the nearest
// plane, in the current bone; a press of the small button changes the state of
// the seed at the tip (as a click on it does). Both go through the controller as
// the studio's actions, so they are logged, undoable and saved.

#include <optional>

#include <osg/MatrixTransform>
#include <osg/ShapeDrawable>

#include "StudioController.h"
#include "device/TrackerDevice.h"

namespace osteon::studio_app {

class StylusSeedTool {
 public:
  explicit StylusSeedTool(StudioController& controller);

  osg::Node* cursor() const { return cursor_.get(); }
  // With the device's state (display space) and display → world (LPS mm).
  void update(const device::DeviceState& state, const osg::Matrixd& display_to_world);
  // Where the tip is, LPS mm, while the stylus is tracked.
  const std::optional<Vec3>& tip() const { return tip_; }

 private:
  void press(bool big);

  StudioController& controller_;
  osg::ref_ptr<osg::MatrixTransform> cursor_;
  osg::ref_ptr<osg::ShapeDrawable> tip_marker_;
  std::optional<Vec3> tip_;
  bool big_was_held_ = false, small_was_down_ = false;
};

}  // namespace osteon::studio_app
