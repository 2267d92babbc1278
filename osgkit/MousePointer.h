#pragma once
// Where the mouse is, for a viewer with several screens: osgViewer lists in each
// mouse event's pointer data the window, then the camera under the mouse, then
// (for a slave camera) the master camera with the mouse carried over into its
// coordinates. Synthetic events (tests) carry none.

#include <osg/Camera>
#include <osgGA/GUIEventAdapter>

namespace osteon::osgkit {

struct MousePointer {
  osg::Camera* camera;
  double x, y;  // normalised device coordinates of `camera`
};

// The camera under the mouse, or `on` when the event lists it; without pointer
// data, `fallback` with the event's own normalised coordinates.
inline MousePointer mousePointer(const osgGA::GUIEventAdapter& event, osg::Camera* fallback,
                                 const osg::Camera* on = nullptr) {
  MousePointer under{nullptr, 0, 0};
  for (unsigned i = 0; i < event.getNumPointerData(); ++i) {
    const osgGA::PointerData* data = event.getPointerData(i);
    auto* camera = dynamic_cast<osg::Camera*>(data->object.get());
    if (!camera) continue;
    const MousePointer pointer{camera, data->getXnormalized(), data->getYnormalized()};
    if (camera == on) return pointer;
    if (!under.camera) under = pointer;
  }
  return under.camera ? under : MousePointer{fallback, event.getXnormalized(), event.getYnormalized()};
}

}  // namespace osteon::osgkit
