// The desktop back-end's OSG side: the window's keys and wheel drive it.
#include <gtest/gtest.h>

#include "osgkit/DesktopTrackerInput.h"
#include "support/OsgEvents.h"

namespace osteon::osgkit {
namespace {

using osgGA::GUIEventAdapter;

device::DisplayConfig monitor() {
  device::DisplayConfig c = device::singleScreenDisplay(520, 320, 600, 64, 1280, 800);
  c.tracker.stylus_depth_mm = 100;
  return c;
}

TEST(DesktopTracker, KeysAreTheButtonsAndAltWheelMovesTheStylusInDepth) {
  device::DesktopTracker tracker(monitor());
  DesktopTrackerInput input(tracker, nullptr);
  test::NoAction action;
  auto key = [&](int k, bool down) {
    auto e = test::keyEvent(k);
    if (!down) e->setEventType(GUIEventAdapter::KEYUP);
    return input.handle(*e, action);
  };
  EXPECT_TRUE(key('g', true));
  EXPECT_EQ(tracker.poll(0).big_button, 1.0);
  EXPECT_TRUE(key('n', true));
  EXPECT_TRUE(tracker.poll(0).small_button);
  key('g', false);
  key('n', false);
  EXPECT_EQ(tracker.poll(0).big_button, 0.0);
  EXPECT_FALSE(tracker.poll(0).small_button);
  EXPECT_FALSE(key('x', true));  // not ours: the viewer's other handlers get it

  osg::ref_ptr<GUIEventAdapter> wheel = new GUIEventAdapter;
  wheel->setEventType(GUIEventAdapter::SCROLL);
  wheel->setScrollingMotion(GUIEventAdapter::SCROLL_UP);
  wheel->setModKeyMask(GUIEventAdapter::MODKEY_LEFT_ALT);
  EXPECT_TRUE(input.handle(*wheel, action));
  EXPECT_EQ(tracker.poll(0).stylus->translation_mm[2], 110);
  EXPECT_FALSE(input.handle(*test::mouseEvent(GUIEventAdapter::MOVE, -1, 1), action));  // the camera may use it too
  const Vec3 corner = tracker.poll(0).stylus->translation_mm;
  EXPECT_NEAR(corner[0], -260.0 * 490 / 600, 1e-9);
  EXPECT_NEAR(corner[1], 160.0 * 490 / 600, 1e-9);
}

}  // namespace
}  // namespace osteon::osgkit
