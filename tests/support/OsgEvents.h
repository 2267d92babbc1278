#pragma once
// Input events and an action adapter for tests of OSG event handlers without a window.

#include <osgGA/GUIActionAdapter>
#include <osgGA/GUIEventAdapter>

namespace osteon::test {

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
