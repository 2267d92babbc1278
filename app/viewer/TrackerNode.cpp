#include "TrackerNode.h"

#include <osg/NodeVisitor>

namespace osteon::viewer {
namespace {

struct ReadDeviceEachFrame : osg::NodeCallback {
  void operator()(osg::Node* node, osg::NodeVisitor* visitor) override {
    const osg::FrameStamp* stamp = visitor->getFrameStamp();
    static_cast<TrackerNode*>(node)->readDevice(stamp ? stamp->getReferenceTime() : 0);
    traverse(node, visitor);
  }
};

}  // namespace

TrackerNode::TrackerNode(osgkit::HeadTrackedDisplay& display, osgkit::InteractiveBoneGraph& graph,
                         editing::BoneEditor& editor, osgkit::Hud& hud, BoneInteraction& interaction)
    : display_(&display), hud_(hud), stylus_(graph, editor) {
  setName("tracker");
  stylus_.onBigPress([&interaction](const osgkit::Pick& pick) { return interaction.takeStylusPress(pick); });
  addChild(stylus_.cursor());
  setUpdateCallback(new ReadDeviceEachFrame);
}

void TrackerNode::readDevice(double time_s) {
  display_->poll(time_s);
  stylus_.update(display_->deviceState(), display_->displayToWorld());
  hud_.showTracker(display_->trackerStatus());
}

}  // namespace osteon::viewer
