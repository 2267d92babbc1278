#pragma once
// Where a mouse event is, in window pixels from the window's bottom left (as
// OpenGL viewports count), whatever input range and y orientation the event has.

#include <utility>

#include <osgGA/GUIEventAdapter>

namespace osteon::studio_app {

inline std::pair<double, double> windowPixelOf(const osgGA::GUIEventAdapter& event) {
  const double x = (event.getX() - event.getXmin()) / (event.getXmax() - event.getXmin()) * event.getWindowWidth();
  double y = (event.getY() - event.getYmin()) / (event.getYmax() - event.getYmin()) * event.getWindowHeight();
  if (event.getMouseYOrientation() == osgGA::GUIEventAdapter::Y_INCREASING_DOWNWARDS) y = event.getWindowHeight() - y;
  return {x, y};
}

}  // namespace osteon::studio_app
