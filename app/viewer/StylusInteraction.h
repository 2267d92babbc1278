#pragma once
// The device node's stylus half (TrackerNode drives it each frame): it places
// the 3D cursor (a stylus with its ray) where the tracked stylus is, and handles
// its buttons. Holding the big button grabs the bone the ray points at, which then
// follows the stylus rigidly until release (one undo step, an editor gesture); the small button
// selects the next bone. Before a grab, the bone the ray points at glows (the
// graph's hover) and the ray ends on it. The stylus points along its own −z axis.
// A press that the press handler takes (the viewer's measuring mode: the point
// where the ray meets the bone) grabs nothing.

#include <functional>
#include <optional>

#include <osg/MatrixTransform>

#include "editing/BoneEditor.h"
#include "osgkit/BonePicking.h"
#include "osgkit/HeadTrackedDisplay.h"
#include "osgkit/InteractiveBoneGraph.h"

namespace osteon::viewer {

class StylusInteraction {
 public:
  // The graph picks; the editor moves (the graph follows it). Both must outlive this.
  StylusInteraction(osgkit::InteractiveBoneGraph& graph, editing::BoneEditor& editor);

  osg::Node* cursor() const { return cursor_.get(); }
  std::optional<size_t> grabbed() const { return grabbed_; }
  std::optional<size_t> pointedAt() const { return graph_.hovered(); }
  // With the device's state (display space) and display → world.
  void update(const device::DeviceState& state, const osg::Matrixd& display_to_world);
  // Offered each big-button press on a bone before it grabs; returns whether it took it.
  void onBigPress(std::function<bool(const osgkit::Pick&)> handler) { press_handler_ = std::move(handler); }

 private:
  osgkit::InteractiveBoneGraph& graph_;
  editing::BoneEditor& editor_;
  osg::ref_ptr<osg::MatrixTransform> cursor_;
  osg::ref_ptr<osg::Geometry> ray_;
  std::function<bool(const osgkit::Pick&)> press_handler_;
  std::optional<size_t> grabbed_;
  osg::Matrixd grab_offset_;  // bone = offset · stylus while held (OSG row vectors)
  bool big_was_held_ = false, small_was_down_ = false;
};

}  // namespace osteon::viewer
