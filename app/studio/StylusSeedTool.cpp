#include "StylusSeedTool.h"

#include <cstdio>

#include <osg/Geode>

#include "SeedPointing.h"
#include "osgkit/InteractiveBoneGraph.h"
#include "osgkit/StylusModel.h"

namespace osteon::studio_app {
namespace {

constexpr double kTipMarkerMm = 2.5;
const osg::Vec4 kOnPlane(0.2f, 0.95f, 0.3f, 1), kOffPlanes(0.6f, 0.6f, 0.65f, 1);

std::string where(const Vec3& p) {
  char text[96];
  std::snprintf(text, sizeof text, "LPS (%.0f, %.0f, %.0f) mm", p[0], p[1], p[2]);
  return text;
}

}  // namespace

StylusSeedTool::StylusSeedTool(StudioController& controller) : controller_(controller) {
  osgkit::StylusModel model = osgkit::makeStylusModel(0);  // the tip places seeds, no ray
  cursor_ = model.cursor;
  tip_marker_ = new osg::ShapeDrawable(new osg::Sphere(osg::Vec3(0, 0, 0), static_cast<float>(kTipMarkerMm)));
  tip_marker_->setColor(kOffPlanes);
  osg::ref_ptr<osg::Geode> tip = new osg::Geode;
  tip->addDrawable(tip_marker_);
  cursor_->addChild(tip);
}

void StylusSeedTool::update(const device::DeviceState& state, const osg::Matrixd& display_to_world) {
  const bool tracked = state.connected && state.stylus;
  cursor_->setNodeMask(tracked ? osgkit::kOverlayMask : 0u);
  if (!tracked) {
    tip_.reset();
    return;
  }
  const osg::Matrixd stylus = osgkit::toMatrix(*state.stylus) * display_to_world;
  cursor_->setMatrix(stylus);
  const osg::Vec3d t = stylus.getTrans();
  tip_ = Vec3{t.x(), t.y(), t.z()};
  const bool on_plane = !controller_.busy() && pointOnNearestPlane(*tip_, controller_.view().crosshair(),
                                                                   controller_.session().ct().smoothed.geometry)
                                                   .has_value();
  tip_marker_->setColor(on_plane ? kOnPlane : kOffPlanes);

  const bool big_held = state.big_button >= device::kBigButtonHeld;
  if (big_held && !big_was_held_) press(true);
  big_was_held_ = big_held;
  if (state.small_button && !small_was_down_) press(false);
  small_was_down_ = state.small_button;
}

void StylusSeedTool::press(bool big) {
  if (controller_.busy()) {
    controller_.say("busy: the stylus waits until the work under way is done");
    return;
  }
  if (big) {
    const auto on =
        pointOnNearestPlane(*tip_, controller_.view().crosshair(), controller_.session().ct().smoothed.geometry);
    if (!on) {
      char said[120];
      std::snprintf(said, sizeof said, "no seed placed: the tip at %s is not within %.0f mm of a plane",
                    where(*tip_).c_str(), kStylusPlaneReachMm);
      controller_.say(said);
      return;
    }
    controller_.request(formats::makeAction(formats::StudioActionKind::AddSeed, *on, 0, controller_.currentBone()));
    return;
  }
  const auto seed = seedNearest(controller_.session().seeds(), *tip_);
  if (!seed) {
    char said[120];
    std::snprintf(said, sizeof said, "no seed within %.0f mm of the tip at %s", kStylusSeedReachMm,
                  where(*tip_).c_str());
    controller_.say(said);
    return;
  }
  controller_.request(toggleSeedAction(*seed, controller_.currentBone()));
}

}  // namespace osteon::studio_app
