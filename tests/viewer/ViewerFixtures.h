#pragma once
// A camera, input events and an action adapter for viewer tests without a window.

#include <osg/Camera>
#include <osgGA/GUIActionAdapter>
#include <osgGA/GUIEventAdapter>

#include "BoneDrag.h"

namespace osteon::test {

// Looking from the front (from −y, LPS anterior) at the origin, head (+z) up,
// 30° field of view; screen right is +x.
inline osg::ref_ptr<osg::Camera> anteriorCamera(double distance_mm = 200) {
  osg::ref_ptr<osg::Camera> camera = new osg::Camera;
  camera->setViewMatrixAsLookAt({0, -distance_mm, 0}, {0, 0, 0}, {0, 0, 1});
  camera->setProjectionMatrixAsPerspective(30, 1, 1, 1000);
  camera->setViewport(0, 0, 400, 400);
  return camera;
}

inline viewer::CameraFrame frameOf(const osg::Camera& camera) {
  return {camera.getViewMatrix(), camera.getProjectionMatrix()};
}

// Events in normalised device coordinates (the input range is [-1, 1], y up).
inline osg::ref_ptr<osgGA::GUIEventAdapter> mouseEvent(osgGA::GUIEventAdapter::EventType type, double x, double y,
                                                        int button = osgGA::GUIEventAdapter::LEFT_MOUSE_BUTTON,
                                                        int modifiers = 0) {
  osg::ref_ptr<osgGA::GUIEventAdapter> e = new osgGA::GUIEventAdapter;
  e->setEventType(type);
  e->setInputRange(-1, -1, 1, 1);
  e->setMouseYOrientation(osgGA::GUIEventAdapter::Y_INCREASING_UPWARDS);
  e->setX(static_cast<float>(x));
  e->setY(static_cast<float>(y));
  e->setButton(button);
  e->setButtonMask(type == osgGA::GUIEventAdapter::RELEASE ? 0 : static_cast<unsigned>(button));
  e->setModKeyMask(static_cast<unsigned>(modifiers));
  return e;
}

inline osg::ref_ptr<osgGA::GUIEventAdapter> keyEvent(int key, int modifiers = 0) {
  osg::ref_ptr<osgGA::GUIEventAdapter> e = new osgGA::GUIEventAdapter;
  e->setEventType(osgGA::GUIEventAdapter::KEYDOWN);
  e->setKey(key);
  e->setUnmodifiedKey(key);
  e->setModKeyMask(static_cast<unsigned>(modifiers));
  return e;
}

struct NoAction : osgGA::GUIActionAdapter {
  void requestRedraw() override {}
  void requestContinuousUpdate(bool) override {}
  void requestWarpPointer(float, float) override {}
};

}  // namespace osteon::test
