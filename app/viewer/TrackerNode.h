#pragma once
// The device node: a node in the scene graph that, each frame in the update
// traversal, reads the tracker (HeadTrackedDisplay::poll) and drives what hangs on
// it. The head moves the eyes of every screen's camera (placed after the
// traversal by HeadTrackedManipulator); the stylus moves the 3D cursor, its child,
// and grabs and carries bones (StylusInteraction); the overlay shows the tracker's
// state, LOST included.

#include <memory>

#include <osg/Group>

#include "BoneInteraction.h"
#include "StylusInteraction.h"
#include "osgkit/HeadTrackedDisplay.h"
#include "osgkit/Hud.h"

namespace osteon::viewer {

class TrackerNode : public osg::Group {
 public:
  // `interaction` takes the stylus's presses while it measures (BoneInteraction::takeStylusPress).
  TrackerNode(osgkit::HeadTrackedDisplay& display, osgkit::InteractiveBoneGraph& graph, editing::BoneEditor& editor,
              osgkit::Hud& hud, BoneInteraction& interaction);

  StylusInteraction& stylus() { return stylus_; }
  // One frame's work, at time `time_s` on the viewer's clock.
  void readDevice(double time_s);

 private:
  osg::ref_ptr<osgkit::HeadTrackedDisplay> display_;
  osgkit::Hud& hud_;
  StylusInteraction stylus_;
};

}  // namespace osteon::viewer
